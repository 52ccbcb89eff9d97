// A planted heap out-of-bounds read. scripts/sanitize.sh builds and runs it under
// AddressSanitizer and requires the report: proof that the sanitizer run is really on.
#include <cstdio>
#include <cstdlib>

int main(int argc, char**) {
  int* values = static_cast<int*>(std::malloc(4 * sizeof(int)));
  for (int i = 0; i < 4; ++i) values[i] = i;
  const int past_the_end = values[3 + argc];  // argc >= 1: one past the end
  std::printf("%d\n", past_the_end);
  std::free(values);
  return 0;
}
