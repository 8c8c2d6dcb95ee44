// The suite file (docs/benchmarks.md): strict like the scenario loader, every complaint an
// InputError with file:line:field. Cases are expanded here and each parsed once, so a bad
// case fails before the first run.
#include <fnmatch.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/suite_internal.h"
#include "centibug/errors.h"

namespace centibug::bench {

using strict_yaml::Field;

namespace internal {

std::vector<std::string> ExpandGlob(const std::string& pattern, const Field& field) {
  namespace fs = std::filesystem;
  const fs::path path(pattern);
  const std::string leaf = path.filename().string();
  if (leaf.find_first_of("*?[") == std::string::npos) {
    std::error_code error;
    if (!fs::is_regular_file(path, error)) field.Fail("file not found: '" + ClipValue(pattern, 200) + "'");
    return {pattern};
  }
  fs::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::vector<std::string> found;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    if (!it->is_regular_file()) continue;
    const std::string name = it->path().filename().string();
    if (fnmatch(leaf.c_str(), name.c_str(), 0) == 0) found.push_back((dir / name).string());
  }
  if (error) field.Fail("cannot list folder '" + dir.string() + "': " + error.message());
  if (found.empty()) field.Fail("no file matches '" + ClipValue(pattern, 200) + "'");
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace internal

namespace {

std::string ReadFile(const std::string& path, const std::string& what) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path, 0, "", "is a directory, not a " + what);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string JoinPath(const std::string& base_dir, const std::string& file) {
  if (std::filesystem::path(file).is_absolute()) return file;
  return (std::filesystem::path(base_dir) / file).lexically_normal().string();
}

void ParseScenarioFiles(const Field& list, const std::string& base_dir, const LoadOptions& options,
                        Suite* suite) {
  for (const Field& item : list.Items()) {
    // Fields are never assigned to: a YAML::Node assignment would overwrite the node itself.
    std::string family = "canonical";
    if (item.node().IsMap()) {
      item.ExpectKeys({"files", "family"});
      if (const std::optional<Field> f = item.Optional("family")) {
        family = f->String();
        if (family.empty()) f->Fail("must not be empty");
      }
    }
    const Field at = item.node().IsMap() ? item.Required("files") : item;
    const std::string pattern = at.String();
    if (pattern.empty()) at.Fail("must not be empty");
    for (const std::string& file : internal::ExpandGlob(JoinPath(base_dir, pattern), at)) {
      BenchCase bench_case;
      bench_case.family = family;
      bench_case.yaml = ReadFile(file, "scenario file");
      bench_case.source = file;
      bench_case.suite_file = at.file();
      bench_case.suite_line = at.line();
      bench_case.suite_field = at.path();
      bench_case.base_dir = std::filesystem::path(file).parent_path().string();
      if (bench_case.base_dir.empty()) bench_case.base_dir = ".";
      // The scenario's own errors name its file and line.
      const ScenarioDef def =
          ParseScenario(bench_case.yaml, bench_case.source, bench_case.base_dir, options);
      bench_case.name = def.name;
      suite->cases.push_back(std::move(bench_case));
    }
  }
}

void ParseGenerators(const Field& list, const std::string& suite_file, const LoadOptions& options,
                     const SuiteLoadProgress& progress, Suite* suite) {
  for (const Field& entry : list.Items()) {
    entry.ExpectKeys({"type", "count", "seed", "params"});
    const Field type = entry.Required("type");
    const GeneratorInfo* info = FindGenerator(type.String());
    if (info == nullptr) {
      std::string known;
      for (const GeneratorInfo& g : Generators()) known += (known.empty() ? "" : ", ") + g.family;
      type.Fail("unknown generator '" + type.String() + "' (expected one of: " + known + ")");
    }
    const int count = static_cast<int>(entry.Required("count").Integer(1, 100000));
    const std::uint64_t seed =
        entry.Optional("seed") ? entry.Required("seed").NonNegativeInteger() : 1;
    std::map<std::string, double> params;
    if (const std::optional<Field> p = entry.Optional("params")) {
      for (const auto& [name, value] : p->Entries()) {
        params[name] = value.Number();
        try {
          CheckGeneratorParam(*info, name, params[name]);
        } catch (const std::invalid_argument& error) {
          value.Fail(error.what());
        }
      }
      // Pairs (min_size <= max_size, ...) only make sense together: reported at `params`.
      try {
        ResolveGeneratorParams(*info, params);
      } catch (const std::invalid_argument& error) {
        p->Fail(error.what());
      }
    }
    for (int i = 0; i < count; ++i) {
      BenchCase bench_case;
      bench_case.family = info->family;
      try {
        bench_case.yaml = GenerateCase(*info, seed, i, params);
      } catch (const std::exception& error) {
        entry.Fail(error.what());
      }
      bench_case.name = info->family + "-" + std::to_string(seed) + "-" + std::to_string(i);
      bench_case.source = suite_file + ":" + bench_case.name;
      bench_case.base_dir = ".";
      bench_case.suite_file = entry.file();
      bench_case.suite_line = entry.line();
      bench_case.suite_field = entry.path();
      try {
        ParseScenario(bench_case.yaml, bench_case.source, bench_case.base_dir, options);
      } catch (const InputError& error) {
        // A generator bug, not the user's: say where the case came from.
        entry.Fail("generated case " + bench_case.name + " is invalid: " + error.what());
      }
      suite->cases.push_back(std::move(bench_case));
      if (progress && suite->cases.size() % kLoadProgressEvery == 0) progress(suite->cases.size());
    }
  }
}

// `planners: all`: every built-in planner with its defaults, not the calibration baselines.
std::vector<PlannerEntry> AllPlanners() {
  std::vector<PlannerEntry> planners;
  for (const PlannerInfo& info : PlannerRegistry()) {
    if (!info.calibration) planners.push_back({info.name, info.name, {}});
  }
  return planners;
}

std::vector<PlannerEntry> ParsePlanners(const Field& field) {
  std::vector<PlannerEntry> planners;
  if (field.node().IsScalar()) {
    if (field.String() != "all") {
      field.Fail("expected 'all' or a list of planners, got '" + ClipValue(field.String()) + "'");
    }
    return AllPlanners();
  }
  std::set<std::string> names;
  for (const Field& item : field.Items()) {
    // `all` as an item: every planner there (`[all, straight, still]` adds the baselines).
    if (item.node().IsScalar() && item.String() == "all") {
      for (PlannerEntry& entry : AllPlanners()) {
        if (!names.insert(entry.name).second) item.Fail("duplicate planner name '" + entry.name + "'");
        planners.push_back(std::move(entry));
      }
      continue;
    }
    PlannerEntry entry;
    if (item.node().IsMap()) item.ExpectKeys({"name", "type", "params"});
    // Fields are never assigned to: a YAML::Node assignment would overwrite the node itself.
    const Field type = item.node().IsMap() ? item.Required("type") : item;
    entry.type = type.String();
    const PlannerInfo* info = FindPlanner(entry.type);
    if (info == nullptr) {
      std::string known;
      for (const PlannerInfo& p : PlannerRegistry()) known += (known.empty() ? "" : ", ") + p.name;
      type.Fail("unknown planner '" + ClipValue(entry.type) + "' (expected one of: " + known + ")");
    }
    entry.name = entry.type;
    const std::optional<Field> name_field =
        item.node().IsMap() ? item.Optional("name") : std::nullopt;
    const Field& name_at = name_field ? *name_field : type;
    if (item.node().IsMap()) {
      if (const std::optional<Field>& name = name_field) {
        entry.name = name->String();
        if (entry.name.empty() || entry.name.find_first_of(",\"\n") != std::string::npos) {
          name->Fail("must be a non-empty name without commas, quotes or line breaks");
        }
      }
      if (const std::optional<Field> params = item.Optional("params")) {
        for (const auto& [key, value] : params->Entries()) {
          entry.params[key] = value.IsBoolLiteral() ? (value.Bool() ? 1.0 : 0.0) : value.Number();
          try {
            ResolveParams(*info, PlannerParams{{key, entry.params[key]}});
          } catch (const std::invalid_argument& error) {
            value.Fail(error.what());
          }
        }
      }
    }
    if (!names.insert(entry.name).second) {
      name_at.Fail("duplicate planner name '" + entry.name +
                   "' (give the second entry its own `name`)");
    }
    planners.push_back(std::move(entry));
  }
  if (planners.empty()) field.Fail("must name at least one planner");
  return planners;
}

TimeLimit ParseLimits(const Field& field) {
  field.ExpectKeys({"max_time_s", "optimal_factor", "min_time_s"});
  TimeLimit limit;
  limit.max_time_s = strict_yaml::NumberOr(field, "max_time_s", limit.max_time_s,
                                                 strict_yaml::Positive());
  limit.optimal_factor = strict_yaml::NumberOr(field, "optimal_factor", limit.optimal_factor,
                                                     strict_yaml::AtLeast(0.0));
  limit.min_time_s = strict_yaml::NumberOr(field, "min_time_s", limit.min_time_s,
                                                 strict_yaml::Positive());
  return limit;
}

}  // namespace

Suite ParseSuite(const std::string& yaml_text, const std::string& source_name,
                 const std::string& base_dir, const LoadOptions& options,
                 const SuiteLoadProgress& progress) {
  const YAML::Node root = strict_yaml::LoadYamlText(yaml_text, source_name);
  if (root.IsNull()) {
    throw InputError(source_name, 1, "", "the suite is empty (it needs at least planners and scenarios)");
  }
  const Field file = strict_yaml::RootField(root, source_name);
  file.ExpectKeys({"name", "description", "scenarios", "generators", "movingai", "variants",
                   "planners", "seeds", "limits"});
  Suite suite;
  suite.source = source_name;
  if (const std::optional<Field> name = file.Optional("name")) {
    suite.name = name->String();
    if (suite.name.empty() ||
        suite.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                     "0123456789_.-") != std::string::npos) {
      name->Fail("must be a non-empty name of letters, digits, '_', '.' and '-'");
    }
  } else {
    suite.name = std::filesystem::path(source_name).stem().string();
  }
  if (const std::optional<Field> d = file.Optional("description")) suite.description = d->String();
  suite.planners = ParsePlanners(file.Required("planners"));
  if (const std::optional<Field> seeds = file.Optional("seeds"); seeds && seeds->node().IsMap()) {
    // A range, for suites with many seeds: {first: F, count: N} = F, F + 1, ..., F + N - 1.
    seeds->ExpectKeys({"first", "count"});
    const std::uint64_t first = seeds->Required("first").NonNegativeInteger();
    const auto count = static_cast<std::uint64_t>(seeds->Required("count").Integer(1, 1000000));
    if (first > UINT64_MAX - count) seeds->Fail("the range passes the largest seed");
    for (std::uint64_t k = 0; k < count; ++k) suite.seeds.push_back(first + k);
  } else if (seeds) {
    std::set<std::uint64_t> seen;
    for (const Field& seed : seeds->Items()) {
      suite.seeds.push_back(seed.NonNegativeInteger());
      if (!seen.insert(suite.seeds.back()).second) seed.Fail("duplicate seed");
    }
    if (suite.seeds.empty()) seeds->Fail("must list at least one seed");
  } else {
    suite.seeds = {1};
  }
  if (const std::optional<Field> limits = file.Optional("limits"))
    suite.limit = ParseLimits(*limits);
  const std::optional<Field> variants = file.Optional("variants");
  if (variants) suite.variants = internal::ParseVariants(*variants);

  if (const std::optional<Field> s = file.Optional("scenarios")) {
    ParseScenarioFiles(*s, base_dir, options, &suite);
  }
  if (const std::optional<Field> g = file.Optional("generators")) {
    ParseGenerators(*g, source_name, options, progress, &suite);
  }
  if (const std::optional<Field> m = file.Optional("movingai")) {
    for (const Field& entry : m->Items()) internal::ParseMovingAiEntry(entry, options, &suite);
  }
  if (suite.cases.empty()) {
    file.Fail("the suite has no scenarios (give scenarios, generators or movingai)");
  }
  std::map<std::string, const BenchCase*> names;
  for (const BenchCase& c : suite.cases) {
    const auto [it, added] = names.emplace(c.name, &c);
    if (!added) {
      throw InputError(c.suite_file, c.suite_line, c.suite_field,
                       "two scenarios are both named '" + ClipValue(c.name) + "' (" +
                           ClipValue(it->second->source) + " and " + ClipValue(c.source) + ")");
    }
  }
  // Every case under every variant, before the first run: a value valid on one scene may
  // clash with another (e.g. more rakes put one start in a wall).
  if (variants) {
    const std::vector<Field> items = variants->Items();
    for (std::size_t v = 0; v < suite.variants.size(); ++v) {
      for (const BenchCase& c : suite.cases) {
        internal::CheckVariant(items[v], suite.variants[v], c, options);
      }
    }
  }
  return suite;
}

Suite LoadSuite(const std::string& path, const LoadOptions& options,
                const SuiteLoadProgress& progress) {
  const std::string text = ReadFile(path, "suite file");
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  if (base_dir.empty()) base_dir = ".";
  return ParseSuite(text, path, base_dir, options, progress);
}

}  // namespace centibug::bench
