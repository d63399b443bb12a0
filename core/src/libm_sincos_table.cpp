// libm's table of sin and cos at i/128 (lane_cos.h), read from the libm this process loaded, so
// that the lanes' cos uses the very numbers the scalar path's std::cos uses. glibc does not
// export the table: its address is found by its contents in libm's read-only segments.
#include "libm_sincos_table.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#if defined(__x86_64__) && defined(__GLIBC__)
#include <dlfcn.h>
#include <link.h>
#define VSCLAB_LIBM_TABLE 1
#else
#define VSCLAB_LIBM_TABLE 0
#endif

namespace vsclab::detail {
namespace {

constexpr std::size_t kEntries = 110;  // i/128 for i = 0 … 109, four doubles each

#if VSCLAB_LIBM_TABLE
/// Whether the 440 doubles at p are such a table: its first entry (0, 0, 1, 0), its values
/// sin(i/128) and cos(i/128) as std::sin and std::cos round them, and each correction below
/// half an ulp of its value.
bool is_table(const double* p) {
  if (!(p[0] == 0.0 && p[1] == 0.0 && p[2] == 1.0 && p[3] == 0.0)) return false;
  for (std::size_t i = 1; i < kEntries; ++i) {
    const double x = static_cast<double>(i) / 128.0;
    const double* e = p + 4 * i;
    if (e[0] != std::sin(x) || e[2] != std::cos(x)) return false;
    for (int k : {0, 2}) {
      const double ulp = std::nextafter(e[k], INFINITY) - e[k];
      if (!(std::fabs(e[k + 1]) <= 0.5 * ulp)) return false;
    }
  }
  return true;
}

struct Search {
  const void* in;  // an address inside libm (its cos)
  const double* found = nullptr;
};

int search_object(dl_phdr_info* info, std::size_t, void* data) {
  auto* s = static_cast<Search*>(data);
  const auto addr = reinterpret_cast<ElfW(Addr)>(s->in);
  bool mine = false;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const ElfW(Addr) lo = info->dlpi_addr + ph.p_vaddr;
    if (ph.p_type == PT_LOAD && addr >= lo && addr < lo + ph.p_memsz) mine = true;
  }
  if (!mine) return 0;
  const double first_sin = std::sin(1.0 / 128.0);
  for (int i = 0; i < info->dlpi_phnum && !s->found; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    // Read-only data: readable, neither written nor executed.
    if (ph.p_type != PT_LOAD || (ph.p_flags & (PF_W | PF_X)) || !(ph.p_flags & PF_R)) continue;
    const auto* begin = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const std::size_t skip = (8 - reinterpret_cast<std::uintptr_t>(begin) % 8) % 8;
    if (ph.p_memsz < skip) continue;
    const std::size_t n = (ph.p_memsz - skip) / sizeof(double);
    const auto* d = reinterpret_cast<const double*>(begin + skip);
    for (std::size_t j = 0; j + 4 * kEntries < n; ++j)
      if (d[j + 4] == first_sin && is_table(d + j)) {
        s->found = d + j;
        break;
      }
  }
  return 1;
}

const double* find_table() {
  if (const char* asked = std::getenv("VSCLAB_LANE_COS"); asked && std::string_view(asked) == "std")
    return nullptr;
  // glibc's ifunc takes its FMA variant of cos (the one lane_cos.h follows) on these CPUs.
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("fma") || !__builtin_cpu_supports("avx2")) return nullptr;
  void* libm = dlopen("libm.so.6", RTLD_NOW | RTLD_NOLOAD);
  if (!libm) return nullptr;
  Search s{dlsym(libm, "cos")};
  dlclose(libm);
  if (!s.in) return nullptr;
  dl_iterate_phdr(search_object, &s);
  return s.found;
}
#endif

}  // namespace

const double* libm_sincos_table() {
#if VSCLAB_LIBM_TABLE
  static const double* const table = find_table();
  return table;
#else
  return nullptr;
#endif
}

}  // namespace vsclab::detail
