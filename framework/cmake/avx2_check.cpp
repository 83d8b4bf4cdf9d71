// Configure-time probe (CMakeLists.txt, IMANAV_AVX2=AUTO): exit 0 if the
// build machine's CPU has AVX2.
int main() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? 0 : 1;
}
