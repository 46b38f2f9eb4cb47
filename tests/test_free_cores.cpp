// The kernel's text that runner/free_cores.cpp reads, in the formats proc(5) documents: the
// fourth field of /proc/loadavg is "runnable/total", and a task's stat line is "tid (comm) state
// ...", where comm is the thread's name (up to 15 bytes, any of them spaces or parentheses).
#include <doctest/doctest.h>

#include <optional>

#include "runner/free_cores.hpp"

using dssi::runner::running_in_stat;
using dssi::runner::runnable_in_loadavg;

TEST_CASE("free cores: the runnable count is the numerator of loadavg's fourth field") {
  CHECK(runnable_in_loadavg("0.89 1.00 1.33 1/114 31402") == std::optional<int>(1));
  CHECK(runnable_in_loadavg("12.50 8.02 4.11 17/2048 991\n") == std::optional<int>(17));
  CHECK_FALSE(runnable_in_loadavg("0.89 1.00 1.33").has_value());       // no fourth field
  CHECK_FALSE(runnable_in_loadavg("0.89 1.00 1.33 x/114 3").has_value());  // not a number
  CHECK_FALSE(runnable_in_loadavg("0.89 1.00 1.33 3 114").has_value());    // no slash
  CHECK_FALSE(runnable_in_loadavg("").has_value());
}

TEST_CASE("free cores: a task's state is the field after the last closing parenthesis") {
  CHECK(running_in_stat("31404 (cat) R 31400 31400 14297 0 -1"));
  CHECK_FALSE(running_in_stat("31404 (dssi) S 31400 31400 14297 0 -1"));
  // a name with spaces and parentheses that would fool a split on the first ')' or on spaces
  CHECK(running_in_stat("7 (a) S (b) R 1 1 1"));
  CHECK_FALSE(running_in_stat("7 (x) R) S 1 1 1"));
  CHECK_FALSE(running_in_stat("7 (x)"));  // cut short
  CHECK_FALSE(running_in_stat(""));
}
