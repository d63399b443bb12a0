#include "tune/tuning_study.h"

#include "study/study_loader.h"

namespace vsclab {

TuningStudy load_tuning_study(const std::filesystem::path& path, const Catalog& catalog,
                              const std::vector<std::string>& overrides) {
  TuningStudy ts;
  ts.file = std::make_unique<loader::StudyFile>(path.string(), nullptr, overrides);
  ts.prepared = load_study_file(*ts.file, catalog);
  ts.tunes = loader::read_tunes(*ts.file, ts.prepared);
  return ts;
}

}  // namespace vsclab
