// Campaign directories: the manifest, the journals, runs.csv, the summary and the kept runs
// (include/arclmi/campaign/campaign_run.hpp).
#include "arclmi/campaign/campaign_run.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arclmi/campaign/builtin_missions.hpp"
#include "arclmi/campaign/run_row.hpp"
#include "arclmi/campaign/summary.hpp"
#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/report/campaign_report.hpp"
#include "arclmi/report/output_directory.hpp"
#include "process_pool.hpp"

namespace arclmi::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kManifestFormat = 1;
constexpr const char* kManifest = "campaign-manifest.json";
constexpr const char* kLock = ".campaign.lock";
constexpr const char* kJournalDir = "journal";
constexpr const char* kRunsCsv = "runs.csv";
constexpr const char* kSummary = "campaign.json";
constexpr const char* kReport = "report.html";
constexpr const char* kKeptDir = "runs";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ------------------------------------------------------------------------------- the manifest

json ManifestOf(const CampaignSource& source, const CampaignPlan& plan, const Shard& shard) {
  return {{"format", kManifestFormat},
          {"campaign", plan.spec().name},
          {"campaign_source", source.campaign_source},
          {"campaign_stem", source.campaign_stem},
          {"campaign_file", source.campaign_text},
          {"mission_source", source.mission.source},
          {"mission_stem", source.mission.stem},
          {"mission_file", source.mission.text},
          {"shard", {shard.index, shard.count}},
          {"runs", plan.run_count()},
          {"columns", RowColumns(plan)}};
}

json ReadManifest(const fs::path& dir) {
  const fs::path p = dir / kManifest;
  json m;
  try {
    m = json::parse(ReadText(p));
  } catch (const json::exception& e) {
    throw CampaignDirError(p.string() + " is not a campaign manifest: " + e.what());
  }
  if (!m.is_object() || m.value("format", 0) != kManifestFormat || !m.contains("campaign_file") ||
      !m.contains("mission_file") || !m.contains("shard")) {
    throw CampaignDirError(p.string() + " is not a campaign manifest of this version (format " +
                           std::to_string(kManifestFormat) + ")");
  }
  return m;
}

CampaignSource SourceOf(const json& manifest) {
  CampaignSource s;
  s.campaign_source = manifest.at("campaign_source").get<std::string>();
  s.campaign_stem = manifest.at("campaign_stem").get<std::string>();
  s.campaign_text = manifest.at("campaign_file").get<std::string>();
  s.mission.source = manifest.at("mission_source").get<std::string>();
  s.mission.stem = manifest.at("mission_stem").get<std::string>();
  s.mission.text = manifest.at("mission_file").get<std::string>();
  return s;
}

Shard ShardOf(const json& manifest) {
  return {manifest.at("shard").at(0).get<std::uint64_t>(),
          manifest.at("shard").at(1).get<std::uint64_t>()};
}

// The first line where two texts differ, for the message.
std::string FirstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ha = static_cast<bool>(std::getline(sa, la));
    const bool hb = static_cast<bool>(std::getline(sb, lb));
    if (!ha && !hb) return "";
    if (ha != hb || la != lb) {
      return "line " + std::to_string(line) + ": '" + (ha ? la : "(end of file)") + "' then, '" +
             (hb ? lb : "(end of file)") + "' now";
    }
  }
}

// -------------------------------------------------------------------------- the directory

// Holds DIR's lock for the life of the call (and of its workers).
class DirLock {
 public:
  explicit DirLock(const fs::path& dir) {
    fd_ = ::open((dir / kLock).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw std::runtime_error("cannot create " + (dir / kLock).string() + ": " +
                               std::strerror(errno));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw CampaignDirError(dir.string() +
                             " is in use by another arclmi campaign process; wait for it to end");
    }
  }
  ~DirLock() { ::close(fd_); }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

bool IsKeptRunName(const std::string& name) {
  return name.size() > 4 && name.rfind("run-", 0) == 0 &&
         std::all_of(name.begin() + 4, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Removes what a campaign wrote into DIR, and nothing else.
void RemoveCampaignFiles(const fs::path& dir) {
  std::error_code ec;
  for (const char* f : {kRunsCsv, kSummary, kReport, kManifest}) fs::remove(dir / f, ec);
  const fs::path journal = dir / kJournalDir;
  if (fs::is_directory(journal)) {
    for (const auto& e : fs::directory_iterator(journal)) {
      if (e.path().extension() == ".csv" || e.path().extension() == ".tmp")
        fs::remove(e.path(), ec);
    }
    fs::remove(journal, ec);  // only if now empty
  }
  const fs::path kept = dir / kKeptDir;
  if (fs::is_directory(kept)) {
    for (const auto& e : fs::directory_iterator(kept)) {
      const std::string name = e.path().filename().string();
      if (IsKeptRunName(name) || (name.rfind(".run-", 0) == 0)) fs::remove_all(e.path(), ec);
    }
    fs::remove(kept, ec);
  }
}

// Whether DIR can be a campaign directory for this manifest: new, empty, the same campaign
// (resume) or, with restart, another campaign's. Throws CampaignDirError; writes nothing.
// Returns whether DIR holds a campaign's files that restart must remove.
bool CheckDir(const fs::path& dir, const json& manifest, bool restart) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw CampaignDirError(dir.string() + " exists and is not a directory");
  if (!fs::exists(dir / kManifest)) {
    if (fs::exists(dir, ec)) {
      for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().filename() != kLock) {
          throw CampaignDirError(
              dir.string() + " is not empty and holds no campaign (no " + kManifest +
              "): a campaign is written into a new or empty directory, or one it was flown into "
              "before; choose another --out");
        }
      }
    }
    return false;
  }
  const json old = ReadManifest(dir);
  std::string why;
  if (old.at("campaign_file") != manifest.at("campaign_file")) {
    why = "the campaign file differs from the one it was flown from (" +
          FirstDifference(old.at("campaign_file").get<std::string>(),
                          manifest.at("campaign_file").get<std::string>()) +
          ")";
  } else if (old.at("mission_file") != manifest.at("mission_file")) {
    why = "the mission file differs from the one it was flown with (" +
          FirstDifference(old.at("mission_file").get<std::string>(),
                          manifest.at("mission_file").get<std::string>()) +
          ")";
  } else if (old.at("shard") != manifest.at("shard")) {
    why = "it holds shard " + std::to_string(old["shard"][0].get<int>()) + "/" +
          std::to_string(old["shard"][1].get<int>()) + ", not " +
          std::to_string(manifest["shard"][0].get<int>()) + "/" +
          std::to_string(manifest["shard"][1].get<int>());
  } else if (old.value("columns", json()) != manifest.at("columns")) {
    why = "its rows have other columns (flown by another version of arclmi)";
  }
  if (!why.empty() && !restart) {
    throw CampaignDirError(dir.string() + " holds campaign '" + old.value("campaign", "") +
                           "' and " + why +
                           "; give --restart to discard its runs and fly this campaign from the "
                           "start, or choose another --out");
  }
  return restart;
}

// Makes DIR this campaign's directory (CheckDir first) and locks it for the call.
// Where DIR may be is the output contract's (report/output_directory.hpp): never `/`, the home or
// working directory, the campaign file's directory, or above them.
std::unique_ptr<DirLock> OpenDir(const fs::path& dir, const json& manifest, bool restart,
                                 const CampaignSource& source) {
  try {
    const fs::path inputs[] = {source.campaign_source};
    report::CheckNotAProtectedPlace(dir, inputs);
  } catch (const report::OutputRefused& e) {
    throw CampaignDirError(e.what());
  }
  const bool remove = CheckDir(dir, manifest, restart);
  fs::create_directories(dir);
  auto lock = std::make_unique<DirLock>(dir);
  if (remove) RemoveCampaignFiles(dir);
  if (!fs::exists(dir / kManifest)) report::WriteJsonFile(dir / kManifest, manifest);
  fs::create_directories(dir / kJournalDir);
  return lock;
}

// ---------------------------------------------------------------------------- the journals

struct JournalRow {
  std::uint64_t run;
  std::uint32_t file;
  std::uint64_t offset;
  std::uint32_t length;  // without the newline
  bool error;            // status `error` (a row from a process that died loses to a real one)
};

struct Journals {
  std::vector<fs::path> files;
  std::vector<JournalRow> rows;  // one per run, sorted by run
  std::uint64_t ignored = 0;     // incomplete or malformed lines
};

// Every complete row of DIR's journals in the shard, sorted by run, each run once (a real row
// wins over an `error` row written for a process that died after writing it).
Journals ReadJournals(const fs::path& dir, const std::string& header, std::size_t columns,
                      std::size_t status_column, const Shard& shard, std::uint64_t total) {
  Journals j;
  const fs::path jd = dir / kJournalDir;
  if (!fs::is_directory(jd)) return j;
  for (const auto& e : fs::directory_iterator(jd)) {
    if (e.is_regular_file() && e.path().extension() == ".csv") j.files.push_back(e.path());
  }
  std::sort(j.files.begin(), j.files.end());
  std::vector<JournalRow> all;
  for (std::uint32_t f = 0; f < j.files.size(); ++f) {
    const std::string text = ReadText(j.files[f]);
    std::size_t pos = text.find('\n');
    if (pos == std::string::npos) continue;  // not even the header: a worker killed at once
    if (text.compare(0, pos, header) != 0) {
      throw CampaignDirError(j.files[f].string() +
                             " has other columns than this campaign's rows; it was not written "
                             "for this campaign");
    }
    ++pos;
    while (pos < text.size()) {
      const std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) {  // a line cut by a kill
        ++j.ignored;
        break;
      }
      const std::vector<std::string> fields =
          SplitCsvLine(std::string_view(text.data() + pos, end - pos));
      std::uint64_t run = 0;
      const auto r = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), run);
      if (fields.size() != columns || r.ec != std::errc() || run >= total || !shard.Contains(run)) {
        ++j.ignored;
      } else {
        all.push_back(
            {run, f, pos, static_cast<std::uint32_t>(end - pos), fields[status_column] == "error"});
      }
      pos = end + 1;
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const JournalRow& a, const JournalRow& b) { return a.run < b.run; });
  for (std::size_t i = 0; i < all.size();) {
    std::size_t k = i, pick = i;
    while (k < all.size() && all[k].run == all[i].run) {
      if (all[pick].error && !all[k].error) pick = k;
      ++k;
    }
    j.rows.push_back(all[pick]);
    i = k;
  }
  return j;
}

// Writes `path` from the journal rows (header first) via a temporary file and a rename; every
// write and the close checked (a full disk names its reason and leaves no temporary).
void WriteRows(const fs::path& path, const std::string& header, const Journals& j) {
  const fs::path tmp = path.parent_path() / (path.filename().string() + ".tmp");
  {
    std::vector<std::ifstream> in;
    for (const fs::path& f : j.files) in.emplace_back(f, std::ios::binary);
    report::FileWriter out(tmp);
    out.Write(header);
    out.Write("\n");
    std::string line;
    for (const JournalRow& r : j.rows) {
      line.resize(r.length);
      in[r.file].seekg(static_cast<std::streamoff>(r.offset));
      in[r.file].read(line.data(), r.length);
      if (!in[r.file]) throw std::runtime_error("cannot read " + j.files[r.file].string());
      line += '\n';
      out.Write(line);
    }
    out.Close();
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
  }
}

std::size_t StatusColumn(const std::vector<std::string>& columns) {
  return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), "status") -
                                  columns.begin());
}

// The next journal prefix: one past the largest invocation number in DIR/journal.
std::string NextJournalPrefix(const fs::path& dir) {
  int last = 0;
  const fs::path jd = dir / kJournalDir;
  if (fs::is_directory(jd)) {
    for (const auto& e : fs::directory_iterator(jd)) {
      const std::string name = e.path().filename().string();
      int n = 0;
      const auto r = std::from_chars(name.data(), name.data() + name.size(), n);
      if (r.ec == std::errc()) last = std::max(last, n);
    }
  }
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", last + 1);
  return buf;
}

// ------------------------------------------------------------------------------ the outputs

// Flies run `run` with full outputs into options.out_dir (replaced as a whole) from the mission
// file it writes there (mission.yaml), and returns the runner's report and the run's row. A run
// whose drawn values the mission rejects, or whose controller cannot be built, gets its
// mission.yaml and the reason, no flight.
struct FlownWithOutputs {
  scenario::MissionRunReport report;
  std::string row;
};

// A run that cannot fly: its directory under the output contract as any other (staged,
// committed, replaceable) with its mission.yaml and the reason, and its row.
FlownWithOutputs Unflown(const CampaignPlan& plan, std::uint64_t run, const RunValues& values,
                         const std::string& text, const scenario::MissionRunOptions& options,
                         const RunFailure& failure) {
  FlownWithOutputs out;
  report::StagedDirectory staged(options.out_dir);
  report::WriteTextFile(staged.path() / "mission.yaml", text);
  out.report.status = failure.status;
  out.report.message = "run " + std::to_string(run) + " cannot fly: " + failure.reason + "\n";
  out.report.out_dir = staged.Commit();
  out.report.committed = true;
  out.row = FormatRow(plan, values, failure);
  return out;
}

FlownWithOutputs FlyWithOutputs(const CampaignPlan& plan, std::uint64_t run,
                                const scenario::MissionRunOptions& options) {
  const RunValues values = plan.Values(run);
  const std::string text = RunMissionText(plan, run);
  scenario::FlightConfig flight;
  try {
    flight = plan.Flight(values);
  } catch (const config::ConfigError& e) {
    return Unflown(plan, run, values, text, options, RunFailure{"invalid", e.message()});
  }
  // A controller that cannot be built is the row FlyRun writes (status error), not an
  // exception that would end the campaign when the run is kept, or the replay.
  try {
    (void)scenario::MakeController(flight);
  } catch (const std::exception& e) {
    return Unflown(plan, run, values, text, options,
                   RunFailure{"error", std::string("the flight threw: ") + e.what()});
  }
  FlownWithOutputs out;
  // The flight is read back from the text written, so the file alone reproduces it.
  const config::MissionFile mission = config::ReadMissionFile(
      config::YamlView::LoadString(text, (options.out_dir / "mission.yaml").string()));
  scenario::MissionRunOptions with_file = options;
  with_file.extra_files.emplace_back("mission.yaml", text);  // committed with the results
  out.report = scenario::RunFlights(mission.name, mission.flights, with_file);
  out.row = FormatRow(plan, values, out.report.summary);
  return out;
}

// runs.csv into a table.
RunTable ReadTable(const CampaignPlan& plan, const fs::path& runs_csv) {
  RunTable t(plan);
  std::ifstream in(runs_csv, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + runs_csv.string());
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) t.Add(SplitCsvLine(line));
  return t;
}

// campaign.json, the kept runs and report.html of a whole campaign whose runs.csv is written.
void Finish(const CampaignPlan& plan, const fs::path& dir, const CampaignRunOptions& options,
            CampaignRunResult& result) {
  const RunTable table = ReadTable(plan, dir / kRunsCsv);
  for (std::size_t i = 0; i < table.size(); ++i) ++result.statuses[ToString(table.outcome(i))];
  const std::vector<KeptRun> kept =
      ChooseKeptRuns(table, options.keep.failures, options.keep.worst, options.keep.metric);
  for (const KeptRun& k : kept) {
    const fs::path out = dir / kKeptDir / KeptRunDirName(k.run);
    if (fs::exists(out / "mission.yaml")) continue;  // kept by an earlier call
    fs::create_directories(out.parent_path());
    scenario::MissionRunOptions o;
    o.out_dir = out;
    o.plots = options.keep.plots;
    o.html_report = true;
    const FlownWithOutputs r = FlyWithOutputs(plan, k.run, o);
    for (const std::string& w : r.report.warnings)
      result.warnings.push_back("run " + std::to_string(k.run) + ": " + w);
  }
  result.kept = kept.size();
  const json summary = CampaignSummaryJson(plan, table, kept);
  for (const auto& [controller, group] : summary.at("overall").items()) {
    if (!group.contains("certified_bound")) continue;
    const json& b = group.at("certified_bound");
    result.bound_outside[controller] = {b.at("runs_outside").get<std::uint64_t>(),
                                        b.at("runs_checked").get<std::uint64_t>()};
  }
  report::WriteJsonFile(dir / kSummary, summary);
  if (options.report) {
    report::WriteTextFile(dir / kReport, report::RenderCampaignReport(
                                             summary, CampaignReportData(plan, table, kept)));
  }
}

// Assembles DIR's rows into runs.csv if they are all in, and finishes a whole campaign.
void Assemble(const CampaignPlan& plan, const fs::path& dir, const Shard& shard,
              const CampaignRunOptions& options, CampaignRunResult& result) {
  const std::vector<std::string> columns = RowColumns(plan);
  const std::string header = CsvLine(columns);
  const Journals j =
      ReadJournals(dir, header, columns.size(), StatusColumn(columns), shard, plan.run_count());
  if (j.rows.size() < result.runs) return;
  WriteRows(dir / kRunsCsv, header, j);
  if (shard.count == 1) Finish(plan, dir, options, result);
  result.complete = true;
}

}  // namespace

std::uint64_t Shard::RunCount(std::uint64_t runs) const {
  return runs / count + (runs % count >= index ? 1 : 0);
}

Shard Shard::Parse(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  auto number = [&](std::string_view part, std::uint64_t& out) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), out);
    return r.ec == std::errc() && r.ptr == part.data() + part.size() && !part.empty();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), s.index) ||
      !number(std::string_view(text).substr(slash + 1), s.count) || s.count == 0 || s.index == 0 ||
      s.index > s.count) {
    throw std::invalid_argument("shard '" + text +
                                "': expected K/N with whole numbers 1 <= K <= N (e.g. 2/4)");
  }
  return s;
}

std::string WithoutTiming(const std::string& row) {
  std::size_t end = row.size();
  for (std::size_t i = 0; i < TimingColumns().size(); ++i) {
    end = row.rfind(',', end - 1);
    if (end == std::string::npos) return row;
  }
  return row.substr(0, end);
}

std::string RunMissionText(const CampaignPlan& plan, std::uint64_t run) {
  const RunValues values = plan.Values(run);
  YAML::Emitter out;
  out << plan.MissionTree(values);
  std::ostringstream text;
  text << "# Run " << run << " of campaign '" << plan.spec().name << "' (mission '"
       << plan.mission_name() << "', controller " << plan.controllers()[values.at.controller]
       << ", grid cell " << values.at.cell << ", draw " << values.at.replicate << ", sample seed "
       << values.sample_seed << "): every grid and drawn value written in.\n"
       << out.c_str() << "\n";
  return text.str();
}

CampaignSource ReadCampaignSource(const fs::path& file) {
  CampaignSource s;
  s.campaign_source = file.string();
  s.campaign_stem = file.stem().string();
  if (!fs::is_regular_file(file))
    throw config::ConfigError(file.string(), 0, 0, "", "cannot read the file (no such file)");
  s.campaign_text = ReadText(file);
  const config::YamlView root = config::YamlView::LoadString(s.campaign_text, s.campaign_source);
  const CampaignSpec spec = ReadCampaignSpec(root, s.campaign_stem);
  if (const auto text = BuiltInMissionText(spec.mission)) {
    s.mission = {"built-in mission " + spec.mission, spec.mission, *text};
    return s;
  }
  const fs::path mission = file.parent_path() / spec.mission;
  if (!fs::is_regular_file(mission)) {
    throw spec.mission_at->Error("no such mission file (" + mission.string() +
                                 ", relative to the campaign file) and no built-in mission of "
                                 "that name (`arclmi list`)");
  }
  s.mission = {mission.string(), mission.stem().string(), ReadText(mission)};
  return s;
}

CampaignPlan PlanOf(const CampaignSource& source) {
  const config::YamlView root =
      config::YamlView::LoadString(source.campaign_text, source.campaign_source);
  return CampaignPlan::Build(ReadCampaignSpec(root, source.campaign_stem), source.mission);
}

CampaignRunResult RunCampaign(const CampaignSource& source, const CampaignRunOptions& options) {
  const CampaignPlan plan = PlanOf(source);
  const fs::path dir = options.out_dir;
  const json manifest = ManifestOf(source, plan, options.shard);
  const auto lock = OpenDir(dir, manifest, options.restart, source);

  CampaignRunResult result;
  result.out_dir = dir;
  result.runs = options.shard.RunCount(plan.run_count());
  const std::vector<std::string> columns = RowColumns(plan);
  const std::string header = CsvLine(columns);
  {
    const Journals j = ReadJournals(dir, header, columns.size(), StatusColumn(columns),
                                    options.shard, plan.run_count());
    result.done_before = j.rows.size();
    std::vector<bool> done(plan.run_count(), false);
    for (const JournalRow& r : j.rows) done[r.run] = true;
    std::vector<std::uint64_t> todo;
    for (std::uint64_t run = options.shard.index - 1; run < plan.run_count();
         run += options.shard.count) {
      if (!done[run]) todo.push_back(run);
    }
    if (!todo.empty()) {
      internal::PoolOptions pool;
      pool.jobs = options.jobs == 0 ? internal::UsableCpus() : options.jobs;
      pool.journal_dir = dir / kJournalDir;
      pool.journal_prefix = NextJournalPrefix(dir);
      pool.header = header;
      pool.stop = options.stop;
      const auto start = std::chrono::steady_clock::now();
      if (options.progress) {
        pool.tick = [&](std::uint64_t flown, std::uint64_t failed) {
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          options.progress({result.done_before + flown, result.runs, flown, failed, elapsed});
        };
      }
      result.flown = internal::FlyInProcesses(plan, todo, pool).flown;
    }
  }
  if (options.stop != nullptr && *options.stop != 0) return result;
  Assemble(plan, dir, options.shard, options, result);
  return result;
}

CampaignRunResult MergeCampaign(const std::vector<fs::path>& shard_dirs,
                                const CampaignRunOptions& options) {
  if (shard_dirs.empty()) throw CampaignDirError("no shard directory given");
  std::vector<json> manifests;
  for (const fs::path& d : shard_dirs) {
    if (!fs::exists(d / kManifest))
      throw CampaignDirError(d.string() + " is not a campaign directory (no " + kManifest + ")");
    manifests.push_back(ReadManifest(d));
  }
  const json& first = manifests.front();
  const std::uint64_t n = ShardOf(first).count;
  std::vector<int> seen(n + 1, -1);
  for (std::size_t i = 0; i < manifests.size(); ++i) {
    const json& m = manifests[i];
    if (m.at("campaign_file") != first.at("campaign_file") ||
        m.at("mission_file") != first.at("mission_file") ||
        m.at("columns") != first.at("columns")) {
      throw CampaignDirError(shard_dirs[i].string() + " belongs to another campaign than " +
                             shard_dirs[0].string() +
                             " (their campaign files, mission files or "
                             "columns differ)");
    }
    const Shard s = ShardOf(m);
    if (s.count != n) {
      throw CampaignDirError(shard_dirs[i].string() + " is shard " + std::to_string(s.index) + "/" +
                             std::to_string(s.count) + ", " + shard_dirs[0].string() + " one of " +
                             std::to_string(n));
    }
    if (seen[s.index] >= 0) {
      throw CampaignDirError(shard_dirs[i].string() + " and " + shard_dirs[seen[s.index]].string() +
                             " are both shard " + std::to_string(s.index) + "/" +
                             std::to_string(n));
    }
    seen[s.index] = static_cast<int>(i);
  }
  for (std::uint64_t k = 1; k <= n; ++k) {
    if (seen[k] < 0) {
      throw CampaignDirError("shard " + std::to_string(k) + "/" + std::to_string(n) +
                             " is missing: give every shard directory of the campaign once");
    }
  }
  const CampaignSource source = SourceOf(first);
  const CampaignPlan plan = PlanOf(source);
  const std::vector<std::string> columns = RowColumns(plan);
  const std::string header = CsvLine(columns);

  // Every shard complete, then their rows in run order into OUT's journal.
  std::vector<Journals> shards(n);
  for (std::uint64_t k = 1; k <= n; ++k) {
    const fs::path& d = shard_dirs[seen[k]];
    const Shard s{k, n};
    shards[k - 1] =
        ReadJournals(d, header, columns.size(), StatusColumn(columns), s, plan.run_count());
    if (shards[k - 1].rows.size() != s.RunCount(plan.run_count())) {
      throw CampaignDirError(d.string() + " (shard " + std::to_string(k) + "/" + std::to_string(n) +
                             ") has " + std::to_string(shards[k - 1].rows.size()) + " of its " +
                             std::to_string(s.RunCount(plan.run_count())) +
                             " runs; finish it first (the same `arclmi campaign run` resumes it)");
    }
  }
  const fs::path dir = options.out_dir;
  const Shard whole;
  const json manifest = ManifestOf(source, plan, whole);
  const auto lock = OpenDir(dir, manifest, options.restart, source);
  CampaignRunResult result;
  result.out_dir = dir;
  result.runs = plan.run_count();
  {
    const Journals have =
        ReadJournals(dir, header, columns.size(), StatusColumn(columns), whole, plan.run_count());
    result.done_before = have.rows.size();
    if (have.rows.size() < plan.run_count()) {
      // One journal of all the shards' rows, interleaved back into run order.
      Journals merged;
      std::vector<std::size_t> next(n, 0);
      for (std::uint64_t k = 0; k < n; ++k) {
        for (const fs::path& f : shards[k].files) merged.files.push_back(f);
      }
      std::vector<std::uint32_t> file_base(n, 0);
      for (std::uint64_t k = 1; k < n; ++k)
        file_base[k] = file_base[k - 1] + static_cast<std::uint32_t>(shards[k - 1].files.size());
      for (std::uint64_t run = 0; run < plan.run_count(); ++run) {
        const std::uint64_t k = run % n;
        JournalRow r = shards[k].rows[next[k]++];
        r.file += file_base[k];
        merged.rows.push_back(r);
      }
      WriteRows(dir / kJournalDir / (NextJournalPrefix(dir) + "-merged.csv"), header, merged);
      result.flown = plan.run_count() - have.rows.size();
    }
  }
  Assemble(plan, dir, whole, options, result);
  return result;
}

ReplayResult ReplayRun(const fs::path& campaign_dir, std::uint64_t run,
                       const scenario::MissionRunOptions& options) {
  if (!fs::exists(campaign_dir / kManifest)) {
    throw CampaignDirError(campaign_dir.string() + " is not a campaign directory (no " + kManifest +
                           ")");
  }
  const json manifest = ReadManifest(campaign_dir);
  const CampaignPlan plan = PlanOf(SourceOf(manifest));
  if (run >= plan.run_count()) {
    throw CampaignDirError("run " + std::to_string(run) + ": the campaign in " +
                           campaign_dir.string() + " has runs 0 to " +
                           std::to_string(plan.run_count() - 1));
  }
  const Shard shard = ShardOf(manifest);
  if (!shard.Contains(run)) {
    throw CampaignDirError("run " + std::to_string(run) + " is not in " + campaign_dir.string() +
                           " (shard " + std::to_string(shard.index) + "/" +
                           std::to_string(shard.count) +
                           "): replay it from its own shard or the "
                           "merged directory");
  }
  const std::vector<std::string> columns = RowColumns(plan);
  const std::string header = CsvLine(columns);
  const Journals j = ReadJournals(campaign_dir, header, columns.size(), StatusColumn(columns),
                                  shard, plan.run_count());
  ReplayResult r;
  for (const JournalRow& row : j.rows) {
    if (row.run != run) continue;
    std::ifstream in(j.files[row.file], std::ios::binary);
    in.seekg(static_cast<std::streamoff>(row.offset));
    r.campaign_row.resize(row.length);
    in.read(r.campaign_row.data(), row.length);
  }
  if (r.campaign_row.empty()) {
    throw CampaignDirError("run " + std::to_string(run) + " has not been flown in " +
                           campaign_dir.string() + " yet (resume the campaign first)");
  }
  FlownWithOutputs flown = FlyWithOutputs(plan, run, options);
  r.report = std::move(flown.report);
  r.row = std::move(flown.row);
  r.matches = WithoutTiming(r.row) == WithoutTiming(r.campaign_row);
  return r;
}

}  // namespace arclmi::campaign
