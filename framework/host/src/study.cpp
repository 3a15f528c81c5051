#include "neuroevo/host/study.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/host/io.hpp"

namespace neuroevo {
namespace {

std::string where(const std::filesystem::path& file, const YAML::Mark& mark) {
  return mark.line >= 0 ? fmt::format("{}:{}", file.string(), mark.line + 1) : file.string();
}

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& what) const {
    throw ConfigError(where(file_, node.Mark()), key, what);
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a single value");
    return node.Scalar();
  }

  std::int64_t integer(const YAML::Node& node, const std::string& key, std::int64_t low, std::int64_t high) const {
    const std::string s = text(node, key);
    std::int64_t v = 0;
    try {
      std::size_t used = 0;
      v = std::stoll(s, &used);
      if (used != s.size()) throw std::invalid_argument(s);
    } catch (const std::exception&) {
      fail(node, key, fmt::format("expected an integer, got '{}'", s));
    }
    if (v < low || v > high) fail(node, key, fmt::format("value {} is out of range [{}, {}]", v, low, high));
    return v;
  }

  double real(const YAML::Node& node, const std::string& key) const {
    const std::string s = text(node, key);
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
    fail(node, key, fmt::format("expected a number, got '{}'", s));
  }

  // `set:` as a map of section.key: value, into "section.key=value" assignments.
  void sets(const YAML::Node& node, const std::string& key, std::vector<std::string>& out) const {
    if (node.IsNull()) return;
    if (!node.IsMap()) fail(node, key, "expected a map of section.key: value");
    for (const auto& kv : node) {
      const std::string name = text(kv.first, key);
      const std::string full = fmt::format("{}.{}", key, name);
      if (name.find('.') == std::string::npos)
        fail(kv.first, full, "expected section.key (e.g. algorithm.generations)");
      out.push_back(fmt::format("{}={}", name, text(kv.second, full)));
    }
  }

  void only(const YAML::Node& map, const std::string& what, std::initializer_list<const char*> keys) const {
    for (const auto& kv : map) {
      const std::string k = text(kv.first, what);
      if (std::find_if(keys.begin(), keys.end(), [&](const char* known) { return k == known; }) == keys.end()) {
        std::string expected;
        for (const char* known : keys) expected += fmt::format("{}{}", expected.empty() ? "" : ", ", known);
        fail(kv.first, what.empty() ? k : fmt::format("{}.{}", what, k),
             fmt::format("unknown key (expected {})", expected));
      }
    }
  }

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

nlohmann::json read_analysis(const Reader& r, const YAML::Node& node) {
  nlohmann::json a = nlohmann::json::object();
  if (node.IsNull()) return a;
  if (!node.IsMap()) r.fail(node, "analysis", "expected a map");
  r.only(node, "analysis",
         {"measures", "lower_is_better", "success", "reference", "reference_label", "paper", "paired", "settings",
          "settings_measure", "gains"});
  for (const char* list : {"measures", "lower_is_better"}) {
    const std::string key = std::string("analysis.") + list;
    if (const auto m = node[list]) {
      if (!m.IsSequence() || m.size() == 0) r.fail(m, key, "expected a list of summary fields");
      a[list] = nlohmann::json::array();
      for (const auto& item : m) a[list].push_back(r.text(item, key));
    }
  }
  if (const auto paper = node["paper"]) {
    if (!paper.IsMap()) r.fail(paper, "analysis.paper", "expected a map of arm: {measure: value}");
    a["paper"] = nlohmann::json::object();
    for (const auto& arm : paper) {
      const std::string name = r.text(arm.first, "analysis.paper");
      if (!arm.second.IsMap()) r.fail(arm.second, "analysis.paper." + name, "expected a map of measure: value");
      for (const auto& kv : arm.second) {
        const std::string measure = r.text(kv.first, "analysis.paper." + name);
        a["paper"][name][measure] = r.real(kv.second, fmt::format("analysis.paper.{}.{}", name, measure));
      }
    }
  }
  const auto arm_pair = [&r](const YAML::Node& pair, const std::string& key) {
    if (!pair.IsSequence() || pair.size() != 2) r.fail(pair, key, "expected two arm names, [A, B]");
    const std::string first = r.text(pair[0], key), second = r.text(pair[1], key);
    if (first == second) r.fail(pair, key, fmt::format("'{}' paired with itself", first));
    return nlohmann::json::array({first, second});
  };
  if (const auto pairs = node["paired"]) {
    if (!pairs.IsSequence() || pairs.size() == 0)
      r.fail(pairs, "analysis.paired", "expected a list of arm pairs, e.g. [[sbb0, sbb1]]");
    a["paired"] = nlohmann::json::array();
    for (std::size_t i = 0; i < pairs.size(); ++i)
      a["paired"].push_back(arm_pair(pairs[i], fmt::format("analysis.paired[{}]", i)));
  }
  if (const auto gains = node["gains"]) {
    if (!gains.IsSequence() || gains.size() == 0)
      r.fail(gains, "analysis.gains",
             "expected a list of two arm pairs each, e.g. [[[sbb0, sbb1], [sbb0_fresh, sbb1_fresh]]]");
    a["gains"] = nlohmann::json::array();
    for (std::size_t i = 0; i < gains.size(); ++i) {
      const std::string key = fmt::format("analysis.gains[{}]", i);
      const auto contrast = gains[i];
      if (!contrast.IsSequence() || contrast.size() != 2)
        r.fail(contrast, key, "expected two arm pairs, [[A, B], [C, D]]: the gain of D over C against B over A");
      a["gains"].push_back(
          nlohmann::json::array({arm_pair(contrast[0], key + "[0]"), arm_pair(contrast[1], key + "[1]")}));
    }
  }
  if (const auto settings = node["settings"]) {
    if (!settings.IsMap() || settings.size() == 0)
      r.fail(settings, "analysis.settings", "expected a map of setting: [arm, ...], e.g. {literal: [sbb0, sbb1]}");
    a["settings"] = nlohmann::json::object();
    for (const auto& kv : settings) {
      const std::string name = r.text(kv.first, "analysis.settings");
      const std::string key = "analysis.settings." + name;
      if (!kv.second.IsSequence() || kv.second.size() == 0) r.fail(kv.second, key, "expected a list of arms");
      a["settings"][name] = nlohmann::json::array();
      for (const auto& arm : kv.second) a["settings"][name].push_back(r.text(arm, key));
    }
    if (!node["settings_measure"])
      r.fail(settings, "analysis.settings_measure", "missing (the measure the settings are set against the paper on)");
  }
  if (const auto m = node["settings_measure"]) {
    if (!node["settings"]) r.fail(m, "analysis.settings_measure", "given without analysis.settings");
    a["settings_measure"] = r.text(m, "analysis.settings_measure");
  }
  if (const auto s = node["success"]) a["success"] = r.text(s, "analysis.success");
  if (const auto ref = node["reference"]) a["reference"] = r.real(ref, "analysis.reference");
  if (const auto label = node["reference_label"]) a["reference_label"] = r.text(label, "analysis.reference_label");
  return a;
}

// An existing run folder: finished (summary.json and a finished checkpoint), partial, or made by another experiment.
StudyRun::State folder_state(const std::filesystem::path& dir, const ResolvedExperiment& experiment,
                             const std::string& arm) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec) || std::filesystem::is_empty(dir, ec)) return StudyRun::State::Pending;
  const auto cp_file = dir / "checkpoint.json";
  if (!std::filesystem::exists(cp_file)) return StudyRun::State::Partial;  // stopped before its first checkpoint
  const nlohmann::json cp = read_json(cp_file, "checkpoint");
  if (!cp.is_object() || !cp.contains("identity") || !cp.at("identity").is_string() ||
      !identity_matches(cp.at("identity").get<std::string>(), experiment))
    throw UsageError(fmt::format(
        "{}: this run folder was made by another experiment than arm '{}' of the study now describes; move it "
        "away, or give the study another --out",
        dir.string(), arm));
  const bool finished = cp.value("finished", false) && std::filesystem::exists(dir / "summary.json");
  return finished ? StudyRun::State::Done : StudyRun::State::Partial;
}

// Letters, digits, '_', '-' and '.': a name that is also a folder name.
bool folder_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_string()) {
    auto s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string quoted = "\"";
    for (const char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  }
  if (v.is_number()) return v.dump();
  return csv_cell(nlohmann::json(v.dump()));  // arrays and objects as their JSON text
}

}  // namespace

// The rows of a runs.csv (as write_runs_csv writes it: a header, then cells quoted where they hold a comma, a quote or
// a line break; lines may end in CRLF, as RFC 4180 has them), each as column → cell. Throws UsageError naming `source`
// and the line of a malformed row.
std::vector<std::map<std::string, std::string>> parse_runs_csv(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> lines;
  std::vector<int> first_line{1};  // the line each row starts on
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false, in_quotes = false;
  int line = 1, quote_line = 1;
  const auto fail = [&](int at, const std::string& what) {
    throw UsageError(fmt::format("{}:{}: {} (runs.csv is the study's record of its finished runs)", source, at, what));
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
    } else if (c == '"') {
      if (!cell.empty() || quoted) fail(line, "a quote inside an unquoted cell");
      quoted = in_quotes = true;
      quote_line = line;
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      continue;  // a CRLF line break (RFC 4180; a spreadsheet's save) is a line break
    } else if (c == ',' || c == '\n') {
      cells.push_back(std::move(cell));
      cell.clear();
      quoted = false;
      if (c == '\n') {
        lines.push_back(std::move(cells));
        cells.clear();
        first_line.push_back(++line);
      }
    } else {
      if (quoted) fail(line, "text after a quoted cell");
      cell += c;
    }
  }
  if (in_quotes) fail(quote_line, "a quoted cell that does not end");
  if (!cell.empty() || !cells.empty() || quoted) {
    cells.push_back(std::move(cell));
    lines.push_back(std::move(cells));
  }
  std::vector<std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const auto& header = lines.front();
  if (const std::set<std::string> names(header.begin(), header.end()); names.size() != header.size())
    fail(1, "a column named twice in the header");
  for (std::size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].size() != header.size())
      fail(first_line[r], fmt::format("{} cells under a header of {}", lines[r].size(), header.size()));
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size(); ++c) row[header[c]] = lines[r][c];
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json StudySpec::to_json() const {
  nlohmann::json arms_json = nlohmann::json::array();
  for (const auto& a : arms) {
    arms_json.push_back({{"name", a.name}, {"label", a.label}, {"config", a.config.string()}, {"set", a.sets}});
    if (a.from) arms_json.back()["from"] = arms[*a.from].name;
  }
  return {{"name", name}, {"file", file.string()}, {"runs", runs},        {"first_seed", first_seed},
          {"jobs", jobs}, {"arms", arms_json},     {"analysis", analysis}};
}

StudySpec load_study(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw UsageError(fmt::format("{}: no such study file", file.string()));
  StudySpec spec;
  spec.file = file;
  spec.text = read_file(file);
  YAML::Node root;
  try {
    root = YAML::Load(spec.text);
  } catch (const YAML::Exception& e) {
    throw UsageError(fmt::format("{}: invalid YAML: {}", where(file, e.mark), e.msg));
  }
  const Reader r(file);
  if (!root.IsMap()) throw UsageError(fmt::format("{}: a study must be a map (name, runs, arms, ...)", file.string()));
  r.only(root, "", {"name", "runs", "first_seed", "jobs", "set", "arms", "analysis"});

  spec.name = root["name"] ? r.text(root["name"], "name") : file.stem().string();
  if (!root["runs"]) throw ConfigError(file.string(), "runs", "missing (how many runs per arm)");
  spec.runs = static_cast<int>(r.integer(root["runs"], "runs", 1, 100000));
  if (root["first_seed"])
    spec.first_seed = static_cast<std::uint64_t>(r.integer(root["first_seed"], "first_seed", 0, std::int64_t{1} << 52));
  if (root["jobs"]) spec.jobs = static_cast<int>(r.integer(root["jobs"], "jobs", 0, 1024));
  std::vector<std::string> common;
  if (root["set"]) r.sets(root["set"], "set", common);
  if (root["analysis"]) spec.analysis = read_analysis(r, root["analysis"]);

  const auto arms = root["arms"];
  if (!arms) throw ConfigError(file.string(), "arms", "missing (a list of arms, each with a name and a config)");
  if (!arms.IsSequence() || arms.size() == 0) r.fail(arms, "arms", "expected a list of arms");
  std::set<std::string> names;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const auto node = arms[i];
    const std::string what = fmt::format("arms[{}]", i);
    if (!node.IsMap()) r.fail(node, what, "expected a map with name and config");
    r.only(node, what, {"name", "label", "config", "set", "from"});
    StudyArm arm;
    arm.where = where(file, node.Mark());
    if (!node["name"]) r.fail(node, what + ".name", "missing");
    arm.name = r.text(node["name"], what + ".name");
    if (!folder_name(arm.name))
      r.fail(node["name"], what + ".name",
             fmt::format("'{}': use letters, digits, '_', '-' and '.' (a folder name)", arm.name));
    if (!names.insert(arm.name).second)
      r.fail(node["name"], what + ".name", fmt::format("'{}' names two arms", arm.name));
    arm.label = node["label"] ? r.text(node["label"], what + ".label") : arm.name;
    if (!node["config"]) r.fail(node, what + ".config", "missing (the arm's experiment config)");
    arm.config = file.parent_path() / r.text(node["config"], what + ".config");
    if (!std::filesystem::is_regular_file(arm.config, ec))
      r.fail(node["config"], what + ".config", fmt::format("no such config file {}", arm.config.string()));
    arm.sets = common;
    if (node["set"]) r.sets(node["set"], what + ".set", arm.sets);
    if (node["from"]) {
      const std::string source = r.text(node["from"], what + ".from");
      const auto it =
          std::find_if(spec.arms.begin(), spec.arms.end(), [&](const StudyArm& a) { return a.name == source; });
      if (it == spec.arms.end())
        r.fail(node["from"], what + ".from",
               fmt::format("'{}' is not an arm listed before this one (an arm starts from an earlier arm's runs)",
                           source));
      arm.from = static_cast<std::size_t>(it - spec.arms.begin());
    }
    spec.arms.push_back(std::move(arm));
  }
  if (spec.analysis.contains("paper"))
    for (const auto& [arm, values] : spec.analysis["paper"].items()) {
      if (!names.contains(arm))
        throw ConfigError(where(file, root["analysis"]["paper"].Mark()), "analysis.paper." + arm,
                          "not an arm of this study");
      // With the measures listed, a figure must name one of them (or the success rate, or `generalization`, the
      // test-set readings); the analysis step checks the same against its default measures.
      if (!spec.analysis.contains("measures")) continue;
      const auto& measures = spec.analysis["measures"];
      for (const auto& [key, value] : values.items())
        if (key != "success" && key != "generalization" &&
            std::find(measures.begin(), measures.end(), key) == measures.end())
          throw ConfigError(where(file, root["analysis"]["paper"][arm].Mark()),
                            fmt::format("analysis.paper.{}.{}", arm, key),
                            fmt::format("not a measure of this study (analysis.measures: {})", measures.dump()));
    }
  if (spec.analysis.contains("settings"))
    for (const auto& [setting, members] : spec.analysis["settings"].items())
      for (const auto& arm : members)
        if (!names.contains(arm.get<std::string>()))
          throw ConfigError(where(file, root["analysis"]["settings"][setting].Mark()), "analysis.settings." + setting,
                            fmt::format("'{}' is not an arm of this study", arm.get<std::string>()));
  if (spec.analysis.contains("settings_measure") && spec.analysis.contains("measures")) {
    const auto& measures = spec.analysis["measures"];
    const std::string m = spec.analysis["settings_measure"].get<std::string>();
    if (std::find(measures.begin(), measures.end(), m) == measures.end())
      throw ConfigError(where(file, root["analysis"]["settings_measure"].Mark()), "analysis.settings_measure",
                        fmt::format("'{}' is not a measure of this study (analysis.measures: {})", m, measures.dump()));
  }
  if (spec.analysis.contains("paired"))
    for (std::size_t i = 0; i < spec.analysis["paired"].size(); ++i)
      for (const auto& arm : spec.analysis["paired"][i])
        if (!names.contains(arm.get<std::string>()))
          throw ConfigError(where(file, root["analysis"]["paired"][i].Mark()), fmt::format("analysis.paired[{}]", i),
                            fmt::format("'{}' is not an arm of this study", arm.get<std::string>()));
  if (spec.analysis.contains("gains"))
    for (std::size_t i = 0; i < spec.analysis["gains"].size(); ++i)
      for (std::size_t j = 0; j < 2; ++j)
        for (const auto& arm : spec.analysis["gains"][i][j])
          if (!names.contains(arm.get<std::string>()))
            throw ConfigError(where(file, root["analysis"]["gains"][i][j].Mark()),
                              fmt::format("analysis.gains[{}][{}]", i, j),
                              fmt::format("'{}' is not an arm of this study", arm.get<std::string>()));
  return spec;
}

StudyPlan plan_study(StudySpec spec, const std::optional<std::filesystem::path>& out, std::optional<int> runs,
                     const Registry& registry) {
  StudyPlan plan;
  if (runs) {
    if (*runs < 1) throw UsageError(fmt::format("--runs {}: a study needs at least one run per arm", *runs));
    spec.runs = *runs;
  }
  plan.out = out ? *out : std::filesystem::path("results") / spec.name;
  plan.spec = std::move(spec);
  const StudySpec& s = plan.spec;
  const auto never = plan.out / ".not-a-run";  // a folder that is never written: planning a fresh run writes nothing
  // The rows of the study's runs.csv that are records (they carry an identity), by arm and run: a run whose folder is
  // gone is finished if its row says so. A record is never dropped: one the plan does not take is an error.
  const auto runs_csv = plan.out / "runs.csv";
  std::map<std::pair<std::string, int>, std::map<std::string, std::string>> rows;
  if (std::error_code ec; std::filesystem::is_regular_file(runs_csv, ec))
    for (auto& row : parse_runs_csv(read_file(runs_csv), runs_csv.string())) {
      if (row["identity"].empty()) continue;  // written before runs.csv carried identities: its folder is the run
      int index = -1;
      try {
        index = std::stoi(row["run"]);
      } catch (const std::exception&) {
        throw UsageError(fmt::format("{}: a row of arm '{}' has run '{}', not a run number", runs_csv.string(),
                                     row["arm"], row["run"]));
      }
      rows[{row["arm"], index}] = std::move(row);
    }
  std::size_t taken = 0;  // records the plan takes, as finished runs or for runs whose folders hold them
  const auto seed_of = [](const std::map<std::string, std::string>& row) {
    const auto it = row.find("seed");
    return it == row.end() ? std::string() : it->second;
  };
  std::vector<std::vector<StudyRun>> per_arm(s.arms.size());
  std::vector<std::vector<ResolvedExperiment>> experiments(s.arms.size());
  for (std::size_t a = 0; a < s.arms.size(); ++a) {
    const StudyArm& arm = s.arms[a];
    for (int i = 0; i < s.runs; ++i) {
      RunOptions options;
      options.config = arm.config;
      options.sets = arm.sets;
      options.sets.emplace_back("experiment.runs=1");
      options.seed = s.first_seed + static_cast<std::uint64_t>(i);
      options.out = never;
      ResolvedExperiment experiment;
      try {
        const ExperimentPlan p = plan_experiment(options, registry);
        experiment = p.runs.front().config;
      } catch (const UsageError& e) {
        throw UsageError(fmt::format("{}: arm '{}': {}", arm.where, arm.name, e.what()));
      }
      StudyRun run;
      run.arm = a;
      run.index = i;
      run.seed = *options.seed;
      run.dir = plan.out / arm.name / fmt::format("run-{:03}", i);
      run.state = folder_state(run.dir, experiment, arm.name);
      run.identity = run_identity(experiment);
      if (const auto row = rows.find({arm.name, i});
          row != rows.end() && seed_of(row->second) == std::to_string(run.seed)) {
        ++taken;
        if (run.state == StudyRun::State::Pending) {
          if (!identity_matches(row->second["identity"], experiment))
            throw UsageError(fmt::format(
                "{}: the row of {}/run-{:03} was made by another experiment than arm '{}' of the study now "
                "describes, and its run folder is gone; move runs.csv away, or give the study another --out",
                runs_csv.string(), arm.name, i, arm.name));
          run.state = StudyRun::State::Done;
          run.recorded = row->second;
        }
      }
      if (run.state == StudyRun::State::Partial) {
        run.command = {"run", "--resume", run.dir.string(), "--quiet"};
      } else {
        run.command = {"run",   arm.config.string(), "--seed", std::to_string(run.seed),
                       "--out", run.dir.string(),    "--quiet"};
        for (const auto& set : options.sets) run.command.insert(run.command.end(), {"--set", set});
      }
      if (arm.from) {
        const std::size_t src = *arm.from;
        // Checked now, before any run: the arm's experiment must continue the source arm's of the same seed.
        check_continuation(experiments[src][static_cast<std::size_t>(i)], experiment, registry,
                           fmt::format("{}: arm '{}' from arm '{}'", arm.where, arm.name, s.arms[src].name));
        run.after = static_cast<std::size_t>(i) * s.arms.size() + src;
        // A run to make needs its source's folder: a source known only by its row is run again.
        StudyRun& source = per_arm[src][static_cast<std::size_t>(i)];
        if (run.state == StudyRun::State::Pending && !source.recorded.empty()) {
          source.state = StudyRun::State::Pending;
          source.recorded.clear();
        }
        if (run.state == StudyRun::State::Pending)
          run.command.insert(run.command.end(), {"--from", per_arm[src][static_cast<std::size_t>(i)].dir.string()});
      }
      experiments[a].push_back(experiment);
      per_arm[a].push_back(std::move(run));
    }
  }
  if (taken < rows.size())
    for (const auto& [key, row] : rows) {
      const std::string& arm = key.first;  // named, not bound: clang 14 cannot capture a structured binding
      const int index = key.second;
      const bool planned =
          std::any_of(s.arms.begin(), s.arms.end(), [&](const StudyArm& a) { return a.name == arm; }) && index >= 0 &&
          index < s.runs && seed_of(row) == std::to_string(s.first_seed + static_cast<std::uint64_t>(index));
      if (!planned)
        throw UsageError(fmt::format(
            "{}: its row of {}/run-{:03} (seed {}) is not a run of this study as planned ({} runs per arm from seed "
            "{}), and runs.csv would lose it; plan at least that run (--runs), or give the study another --out",
            runs_csv.string(), arm, index, seed_of(row), s.runs, s.first_seed));
    }
  for (int i = 0; i < s.runs; ++i)
    for (auto& arm_runs : per_arm) plan.runs.push_back(std::move(arm_runs[static_cast<std::size_t>(i)]));
  return plan;
}

int write_runs_csv(const StudyPlan& plan) {
  std::vector<std::pair<const StudyRun*, nlohmann::json>> rows;
  std::set<std::string> fields;
  for (const StudyRun& run : plan.runs) {
    nlohmann::json summary = nlohmann::json::object();
    const auto file = run.dir / "summary.json";
    if (!run.recorded.empty()) {
      // Cells as they were read (empty ones too, which keep their column), so that the row is written back as it was.
      for (const auto& [k, v] : run.recorded) summary[k] = v;
      for (const char* k : {"arm", "run", "seed"}) summary.erase(k);
    } else if (std::filesystem::exists(file)) {
      summary = read_json(file, "summary");
      if (!summary.is_object()) throw UsageError(fmt::format("{}: expected a JSON object", file.string()));
      summary["identity"] = run.identity;
    } else {
      continue;
    }
    for (const auto& [k, v] : summary.items()) fields.insert(k);
    rows.emplace_back(&run, std::move(summary));
  }
  fields.erase("seed");
  std::string csv = "arm,run,seed";
  for (const auto& f : fields) csv += "," + f;
  csv += "\n";
  std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
    return std::tie(x.first->arm, x.first->index) < std::tie(y.first->arm, y.first->index);
  });
  for (const auto& [run, summary] : rows) {
    csv += fmt::format("{},{},{}", plan.spec.arms[run->arm].name, run->index, run->seed);
    for (const auto& f : fields) csv += "," + (summary.contains(f) ? csv_cell(summary[f]) : std::string());
    csv += "\n";
  }
  write_file_atomic(plan.out / "runs.csv", csv);
  return static_cast<int>(rows.size());
}

}  // namespace neuroevo
