/* How long a cache line takes to go from one CPU to another and back: two threads, pinned to the
 * first two CPUs this process may run on, hand a counter back and forth through one line.
 * Prints the median of 5 trials of 100,000 round trips, in nanoseconds.
 *
 *   cc -O2 -pthread tools/core_round_trip.c -o /tmp/core_round_trip && /tmp/core_round_trip
 *
 * Why it is a tool: on this VM the round trip is about 110-130 ns for some minutes and about
 * 400-500 ns for others (the host places the two vCPUs near each other or far apart), and a
 * 2-thread run of dssi moves with it (docs/performance.md, "The 2-thread noise is the host's
 * core-to-core latency"). tools/bench.py measures it beside every 2-thread run. */
#define _GNU_SOURCE
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { kTrips = 100000, kTrials = 5 };
static _Alignas(64) atomic_long ball;
static int cpus[2];

static void pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

static void* partner(void* arg) {
  (void)arg;
  pin(cpus[1]);
  for (long i = 0; i < (long)kTrips * kTrials; ++i) {
    while (atomic_load_explicit(&ball, memory_order_acquire) != 2 * i + 1) {
    }
    atomic_store_explicit(&ball, 2 * i + 2, memory_order_release);
  }
  return NULL;
}

static int by_value(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

int main(void) {
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return 1;
  int found = 0;
  for (int c = 0; c < CPU_SETSIZE && found < 2; ++c)
    if (CPU_ISSET(c, &allowed)) cpus[found++] = c;
  if (found < 2) {
    fprintf(stderr, "core_round_trip: this process may run on one CPU only\n");
    return 1;
  }
  pin(cpus[0]);
  pthread_t t;
  if (pthread_create(&t, NULL, partner, NULL) != 0) return 1;
  double ns[kTrials];
  long i = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long k = 0; k < kTrips; ++k, ++i) {
      atomic_store_explicit(&ball, 2 * i + 1, memory_order_release);
      while (atomic_load_explicit(&ball, memory_order_acquire) != 2 * i + 2) {
      }
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    ns[trial] = ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / kTrips;
  }
  pthread_join(t, NULL);
  qsort(ns, kTrials, sizeof ns[0], by_value);
  printf("%.1f\n", ns[kTrials / 2]);
  return 0;
}
