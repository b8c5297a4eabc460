#include "chain_run.hpp"

#include "conbe/report/timeline_csv.hpp"
#include "conbe/testing/process.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace conbe::replay_tests {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kChain{"conbe-dataset", "conbe-replay",  "conbe-dopamine", "conbe-motivation",
                                      "conbe-cognition", "conbe-emotion", "conbe-behavior", "conbe-report", "conbe-launch"};

fs::path cache_dir() { return fs::path(CONBE_BUILD_DIR) / "replay-expression"; }

/// Newest modification time of the chain's executables, configs and the pattern tables cognition learns.
fs::file_time_type newest_input() {
  fs::file_time_type newest = fs::file_time_type::min();  // not {}: the file clock's epoch is in the future
  for (const auto& exe : kChain) newest = std::max(newest, fs::last_write_time(testing::bin(exe)));
  for (const char* config : {"replay", "vision", "dopamine", "motivation", "cognition", "emotion", "behavior", "report"}) {
    const fs::path file = fs::path(CONBE_SOURCE_DIR) / "bringup" / "config" / (std::string(config) + ".yaml");
    if (fs::exists(file)) newest = std::max(newest, fs::last_write_time(file));
  }
  // the launch file conbe-report runs the chain with
  newest = std::max(newest, fs::last_write_time(fs::path(CONBE_SOURCE_DIR) / "bringup" / "expression.yaml"));
  // cognition trains its maps from these at start-up (Tables A.1, A.2)
  for (const auto& entry : fs::directory_iterator(fs::path(CONBE_SOURCE_DIR) / "components" / "cognition" / "data"))
    newest = std::max(newest, fs::last_write_time(entry.path()));
  return newest;
}

bool fresh(const fs::path& file, fs::file_time_type newest) { return fs::exists(file) && fs::last_write_time(file) > newest; }

class FileLock {
 public:
  explicit FileLock(const fs::path& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~FileLock() {
    if (fd_ >= 0) {
      ::flock(fd_, LOCK_UN);
      ::close(fd_);
    }
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

bool run(std::vector<std::string> argv, std::chrono::seconds timeout, std::string& error) {
  testing::Process p(std::move(argv));
  const auto code = p.wait(timeout);
  if (!code || *code != 0) {
    error = "exit " + (code ? std::to_string(*code) : std::string("timeout")) + ":\n" + p.output();
    return false;
  }
  return true;
}

}  // namespace

bool chain_built() {
  for (const auto& exe : kChain) {
    if (!fs::exists(testing::bin(exe))) return false;
  }
  return true;
}

namespace {

std::optional<std::vector<report::TimelineRow>> timeline_of(const fs::path& dataset, const std::string& run_name,
                                                            const std::string& mode, fs::file_time_type newest,
                                                            std::string& error,
                                                            const std::vector<std::string>& replay_overrides = {}) {
  std::string variant;  // one cached run per set of overrides
  for (const auto& o : replay_overrides) variant += "_" + o.substr(0, o.find(':')) + "-" + o.substr(o.find('=') + 1);
  const fs::path out = cache_dir() / (run_name + "_" + mode + variant);
  const fs::path csv = out / "timeline.csv";
  if (!fresh(csv, newest) || fs::last_write_time(csv) < fs::last_write_time(dataset / "manifest.yaml")) {
    fs::remove_all(out);
    std::vector<std::string> argv{testing::bin("conbe-report"), "--params",
                                  std::string(CONBE_SOURCE_DIR) + "/bringup/config/report.yaml",
                                  "dataset:=" + dataset.string(), "output_dir:=" + out.string(), "mode:=" + mode};
    if (!replay_overrides.empty()) {
      std::string list = "replay_overrides:=[";
      for (const auto& o : replay_overrides) list += (list.back() == '[' ? "" : ", ") + o;
      argv.push_back(list + "]");
    }
    if (!run(argv, std::chrono::seconds(600), error)) return std::nullopt;
  }
  std::ifstream in(csv);
  return report::read_timeline_csv(in, csv.string());
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += a + "\n";
  return s;
}

/// Writes the dataset `name` with `args` unless the cached one has the same arguments and is newer
/// than the generator. Call with the cache lock held.
bool ensure_dataset(const fs::path& dataset, const std::vector<std::string>& args, std::string& error) {
  const fs::path stamp = dataset / "generator_args.txt";
  std::string previous;
  if (std::ifstream in(stamp); in) previous.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (previous == joined(args) && fresh(dataset / "manifest.yaml", fs::last_write_time(testing::bin("conbe-dataset"))))
    return true;
  fs::remove_all(dataset);
  std::vector<std::string> argv{testing::bin("conbe-dataset"), "--out", dataset.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  if (!run(argv, std::chrono::seconds(300), error)) return false;
  std::ofstream(stamp) << joined(args);
  return true;
}

}  // namespace

std::string generated_dataset(const std::string& name, const std::vector<std::string>& dataset_args, std::string& error) {
  fs::create_directories(cache_dir());
  FileLock lock(cache_dir() / "lock");
  const fs::path dataset = cache_dir() / name;
  return ensure_dataset(dataset, dataset_args, error) ? dataset.string() : std::string();
}

std::optional<std::vector<report::TimelineRow>> dataset_timeline(const std::string& name,
                                                                 const std::vector<std::string>& dataset_args,
                                                                 const std::string& mode, std::string& error) {
  fs::create_directories(cache_dir());
  FileLock lock(cache_dir() / "lock");
  const fs::path dataset = cache_dir() / name;
  if (!ensure_dataset(dataset, dataset_args, error)) return std::nullopt;
  return timeline_of(dataset, name, mode, newest_input(), error);
}

std::optional<std::vector<report::TimelineRow>> chain_timeline(int condition, const std::string& mode, std::string& error,
                                                               const std::vector<std::string>& replay_overrides) {
  fs::create_directories(cache_dir());
  FileLock lock(cache_dir() / "lock");
  const auto newest = newest_input();
  fs::path dataset = cache_dir() / ("condition" + std::to_string(condition));
#ifdef CONBE_BUNDLED_DATASETS
  // the build's bundled scenarios (target `datasets`: the same options, generated at build time)
  const fs::path bundled = fs::path(CONBE_BUNDLED_DATASETS) / ("condition" + std::to_string(condition));
  if (fs::exists(bundled / "manifest.yaml")) dataset = bundled;
#endif
  // a dataset depends on the generator only
  if (dataset.parent_path() == cache_dir() &&
      !ensure_dataset(dataset, {"--condition", std::to_string(condition), "--duration", "20", "--seed", std::to_string(condition)},
                      error)) {
    return std::nullopt;
  }
  return timeline_of(dataset, "condition" + std::to_string(condition), mode, newest, error, replay_overrides);
}

}  // namespace conbe::replay_tests
