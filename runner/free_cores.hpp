#pragma once
// How many of this process's cores no other process wants right now, from the kernel's count of
// runnable threads. The thread tuner (runner/thread_tuner.hpp) asks before it times a window at
// several threads: beside a CPU-bound process on a 2-core machine that window costs a scheduler
// slice (16 ms) for nothing, and only the kernel can say so without paying it.
#include <optional>
#include <string_view>

namespace dssi::runner {

// Cores this process may run on, less the runnable threads that are not its own (the kernel's
// `nr_running` in /proc/loadavg less this process's threads in state R), at least 0. Empty where
// that cannot be told: not Linux, a file unreadable, or an affinity mask narrower than the online
// cores (a cluster job pinned to some cores: the count is the whole node's, and the others'
// threads may be on cores this process never uses).
std::optional<int> free_cores();

// Whether that answer leaves no core for a second thread (the one this thread runs on at most):
// where it does, a second thread would wait a scheduler slice at every barrier.
inline bool no_core_for_second_thread(std::optional<int> free) { return free && *free <= 1; }

// The parts of it that read the kernel's text:
// the runnable threads in a /proc/loadavg line ("0.50 0.80 1.00 3/345 12345": 3)
std::optional<int> runnable_in_loadavg(std::string_view line);
// whether a /proc/<pid>/task/<tid>/stat line says running or runnable ("12 (name) R ..."; the
// name may hold spaces and parentheses, so the state is the field after the last ')')
bool running_in_stat(std::string_view line);

}  // namespace dssi::runner
