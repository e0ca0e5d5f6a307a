// Link probes of the no-heap rule (CMakeLists.txt): built only by the tests m4_no_heap_*, each must
// fail to link with the image's link options, except SKID_HEAP_PROBE_NONE, the positive control.
#include <cstdlib>
#include <new>

int main() {
#if defined(SKID_HEAP_PROBE_MALLOC)
  void* volatile p = std::malloc(16);
  return p == nullptr ? 1 : 0;
#elif defined(SKID_HEAP_PROBE_NEW)
  int* volatile p = new int(3);
  return *p == 3 ? 0 : 1;
#elif defined(SKID_HEAP_PROBE_NONE)
  int volatile v = 3;
  return v == 3 ? 0 : 1;
#else
#error "define one SKID_HEAP_PROBE_*"
#endif
}
