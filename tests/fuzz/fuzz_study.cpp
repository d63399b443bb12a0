// Fuzzes the study-file loader: any input must either load or be refused with a ConfigError.
// Anything else (a crash, a sanitizer report, another exception) is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "vsclab/core/error.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vsclab::Catalog& catalog = vsclab::builtin_catalog();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vsclab::PreparedStudy s = vsclab::load_study_text(text, "fuzz.toml", catalog);
    (void)s;
  } catch (const vsclab::ConfigError&) {
  }
  return 0;
}
