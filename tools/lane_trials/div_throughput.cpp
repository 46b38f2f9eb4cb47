// How fast this CPU divides and takes square roots of 8-lane (zmm) and 4-lane (ymm) doubles, in
// throughput: 8 independent chains each (docs/performance.md, "The owners in one load, and the sums
// one window behind"). g++ -O2 -march=x86-64-v4 tools/lane_trials/div_throughput.cpp -o /tmp/div && /tmp/div
#include <immintrin.h>
#include <chrono>
#include <cstdio>
int main() {
  const int N = 1 << 24;
  __m512d a[8], b = _mm512_set1_pd(1.0000001);
  for (int i = 0; i < 8; ++i) a[i] = _mm512_set1_pd(1.5 + i);
  auto t0 = std::chrono::steady_clock::now();
  for (int n = 0; n < N; ++n) {
    for (int i = 0; i < 8; ++i) a[i] = _mm512_sqrt_pd(a[i]);
    asm volatile("" : "+v"(a[0]), "+v"(a[1]), "+v"(a[2]), "+v"(a[3]), "+v"(a[4]), "+v"(a[5]), "+v"(a[6]), "+v"(a[7]));
  }
  auto t1 = std::chrono::steady_clock::now();
  for (int n = 0; n < N; ++n) {
    for (int i = 0; i < 8; ++i) a[i] = _mm512_div_pd(a[i], b);
    asm volatile("" : "+v"(a[0]), "+v"(a[1]), "+v"(a[2]), "+v"(a[3]), "+v"(a[4]), "+v"(a[5]), "+v"(a[6]), "+v"(a[7]));
  }
  auto t2 = std::chrono::steady_clock::now();
  __m256d c[8], e = _mm256_set1_pd(1.0000001);
  for (int i = 0; i < 8; ++i) c[i] = _mm256_set1_pd(1.5 + i);
  for (int n = 0; n < N; ++n) {
    for (int i = 0; i < 8; ++i) c[i] = _mm256_div_pd(c[i], e);
    asm volatile("" : "+v"(c[0]), "+v"(c[1]), "+v"(c[2]), "+v"(c[3]), "+v"(c[4]), "+v"(c[5]), "+v"(c[6]), "+v"(c[7]));
  }
  auto t3 = std::chrono::steady_clock::now();
  double s = 0; for (int i = 0; i < 8; ++i) s += a[i][0] + c[i][0];
  auto ns = [](auto x, auto y) { return std::chrono::duration<double, std::nano>(y - x).count(); };
  printf("sqrt zmm %.2f ns/op, div zmm %.2f ns/op, div ymm %.2f ns/op (%g)\n", ns(t0, t1) / N / 8, ns(t1, t2) / N / 8, ns(t2, t3) / N / 8, s);
}
