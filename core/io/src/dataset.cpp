#include "radbias/io/dataset.h"

#include <filesystem>
#include <system_error>

#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/io/text_file.h"
#include "radbias/io/truth_json.h"

namespace radbias::io {

Result<bool> write_dataset(const std::string& dir, const std::vector<Radar>& radars,
                           const std::vector<Plot>& plots, const Scenario* truth) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return Result<bool>::failure(dir + ": cannot create directory: " + error.message());
  }
  const std::filesystem::path out(dir);
  if (auto written = write_plots_csv((out / "plots.csv").string(), plots); !written) {
    return written;
  }
  if (auto written = write_sites_yaml((out / "sites.yaml").string(), radars); !written) {
    return written;
  }
  if (truth != nullptr) {
    return write_text_file((out / "truth.json").string(), truth_json(*truth).dump(2) + "\n");
  }
  return true;
}

}  // namespace radbias::io
