// SPDX-License-Identifier: GPL-3.0-or-later
#include "arguments.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <sstream>

#include "meshqa/result.h"
#include "terminal.h"

namespace meshqa::cli {
namespace {

constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();

OptionDecl json_option() { return {"json", "", "", "print JSON"}; }
OptionDecl csv_option() { return {"csv", "", "", "print CSV"}; }
OptionDecl strict_option() {
  return {"strict", "", "", "refuse a mesh that needs repair (non-manifold, degenerate or duplicate faces, polygons)"};
}

OptionDecl out(const std::string& what) { return {"out", "-o", what, "where to write"}; }

const std::vector<OptionDecl>& common_options() {
  static const std::vector<OptionDecl> options = {
      {"quiet", "-q", "", "no progress bar (it is also hidden when stderr is not a terminal)"},
      {"threads", "", "N", "use at most N threads"},
      {"help", "-h", "", "print this help"},
  };
  return options;
}

bool is_long_option(const std::string& word) { return word.size() > 2 && word.rfind("--", 0) == 0; }

const OptionDecl* find_option(const VerbDecl& verb, const std::string& word) {
  for (const auto* list : {&verb.options, &common_options()})
    for (const OptionDecl& o : *list)
      if (word == "--" + o.name || (!o.alias.empty() && word == o.alias)) return &o;
  return nullptr;
}

const ParamSpec* find_param(const ParamList* params, const std::string& name) {
  if (params)
    for (const ParamSpec& s : *params)
      if (s.name == name) return &s;
  return nullptr;
}

bool is_bool_word(const std::string& w) {
  return w == "true" || w == "false" || w == "on" || w == "off" || w == "yes" || w == "no" || w == "1" || w == "0";
}

std::string see_help(const VerbDecl& verb) { return " (see meshqa " + verb.name + " --help)"; }

std::string unknown_option(const VerbDecl& verb, const std::string& word, const ParamList* params) {
  std::string text = "meshqa " + verb.name + ": unknown option " + word;
  if (params && !params->empty()) {
    std::string names;
    for (const ParamSpec& s : *params) names += (names.empty() ? "--" : ", --") + s.name;
    text += "; the plugin's parameters are " + names;
  }
  return text + see_help(verb);
}

class Parser {
 public:
  Parser(const VerbDecl& verb, const std::vector<std::string>& words, const ParamList* params)
      : verb_(verb), words_(words), params_(params) {}

  Arguments parse() {
    for (i_ = 0; i_ < words_.size(); ++i_) {
      const std::string& word = words_[i_];
      if (word == "--") {
        args_.positionals.insert(args_.positionals.end(), words_.begin() + static_cast<std::ptrdiff_t>(i_) + 1,
                                 words_.end());
        break;
      }
      if (const OptionDecl* o = find_option(verb_, word))
        option(*o, word);
      else if (is_long_option(word))
        parameter(word.substr(2));
      else if (word.size() > 1 && word[0] == '-' &&
               !(std::isdigit(static_cast<unsigned char>(word[1])) || word[1] == '.'))
        throw UsageError(unknown_option(verb_, word, params_));
      else
        args_.positionals.push_back(word);
    }
    if (args_.help) return args_;
    const std::size_t n = args_.positionals.size();
    if (n < verb_.min_positionals)
      throw UsageError("meshqa " + verb_.name + ": missing arguments; usage: " + usage_line(verb_));
    if (n > verb_.max_positionals)
      throw UsageError("meshqa " + verb_.name + ": unexpected argument '" + args_.positionals[verb_.max_positionals] +
                       "'; usage: " + usage_line(verb_));
    return args_;
  }

 private:
  // A value follows unless the next word is an option; negative numbers ("-0.5")
  // are values.
  const std::string& take_value(const std::string& option) {
    if (i_ + 1 >= words_.size() || is_long_option(words_[i_ + 1]) || find_option(verb_, words_[i_ + 1]))
      throw UsageError("meshqa " + verb_.name + ": " + option + " needs a value" + see_help(verb_));
    return words_[++i_];
  }

  void option(const OptionDecl& o, const std::string& word) {
    if (o.name == "help") args_.help = true;
    if (o.value.empty())
      args_.flags.insert(o.name);
    else
      args_.values[o.name] = take_value(word);
  }

  void parameter(std::string name) {
    std::optional<std::string> text;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      text = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (const OptionDecl* o = find_option(verb_, "--" + name); o && text) {  // --out=DIR
      if (o->value.empty()) throw UsageError("meshqa " + verb_.name + ": --" + name + " takes no value");
      args_.values[o->name] = *text;
      return;
    }
    const ParamSpec* spec = find_param(params_, name);
    if (!spec) throw UsageError(unknown_option(verb_, "--" + name, params_));
    if (!text) {
      const bool has_next =
          i_ + 1 < words_.size() && !is_long_option(words_[i_ + 1]) && !find_option(verb_, words_[i_ + 1]);
      if (spec->type == ParamType::Bool && !(has_next && is_bool_word(words_[i_ + 1])))
        text = "true";
      else
        text = take_value("--" + name);
    }
    args_.parameters[name] = *text;
  }

  const VerbDecl& verb_;
  const std::vector<std::string>& words_;
  const ParamList* params_;
  std::size_t i_ = 0;
  Arguments args_;
};

std::string option_text(const OptionDecl& o) {
  std::string text = o.alias.empty() ? "    --" + o.name : "-" + o.alias.substr(1) + ", --" + o.name;
  if (!o.value.empty()) text += " " + o.value;
  return "  " + text;
}

}  // namespace

std::optional<std::string> Arguments::value(const std::string& name) const {
  auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::optional<int> Arguments::threads() const {
  const auto text = value("threads");
  if (!text) return std::nullopt;
  int n = 0;
  auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), n);
  if (ec != std::errc() || ptr != text->data() + text->size() || n < 1)
    throw UsageError("--threads needs a positive integer, got '" + *text + "'");
  return n;
}

const std::vector<VerbDecl>& verbs() {
  static const std::vector<VerbDecl> all = {
      {"list",
       "",
       "the installed plugins with version, role and citation, and the folders searched",
       0,
       0,
       {json_option()}},
      {"help", "PLUGIN", "what a plugin does, its citation and its parameters", 1, 1, {json_option()}},
      {"info",
       "MESH",
       "counts, bounding box, manifoldness, boundaries, components",
       1,
       1,
       {json_option(), strict_option()}},
      {"filter",
       "PLUGIN IN",
       "apply a filter and save the result (atomically)",
       2,
       2,
       {out("OUT"), strict_option()},
       PluginArgument::Filter},
      {"metric",
       "PLUGIN REF DIST",
       "compare two meshes with one metric",
       3,
       3,
       {json_option(),
        csv_option(),
        {"with-maps", "", "", "put the per-vertex maps' values into the JSON"},
        {"map", "", "OUT.ply", "save the result's per-vertex maps as PLY vertex properties (with colours)"},
        {"map-name", "", "NAME", "the map written as `quality` and coloured (default: the first)"},
        {"colormap", "", "NAME", "colours of the saved map: viridis, coolwarm, mepp (default: viridis)"},
        {"range", "", "LO:HI", "values mapped onto the colour map's ends (default: the map's min and max)"},
        strict_option()},
       PluginArgument::Metric},
      {"compare",
       "REF DIST",
       "every applicable metric with its defaults, in one table",
       2,
       2,
       {json_option(),
        csv_option(),
        {"with-maps", "", "", "put the per-vertex maps' values into the JSON"},
        strict_option()}},
      {"sweep",
       "SPEC.json",
       "models x distortions x metrics (or scored pairs), cached on content and resumable",
       1,
       1,
       {out("DIR"),
        {"shard", "", "K/N|slurm", "run the K-th of N balanced slices of the jobs (slurm: this array task's)"},
        {"slurm", "", "N", "write sbatch scripts for an N-task array and its merge, and print how to submit them"},
        {"cache", "", "DIR", "keep the cache in DIR instead of OUT/cache (shards may share one)"},
        {"maps", "", "DIR", "save every result's per-vertex maps (PLY) into DIR"},
        {"in-process", "", "", "run the jobs in this process (faster to start; a crashing plugin ends the sweep)"},
        {"time-limit", "", "S", "stop a job that runs longer than S seconds; its rows fail with the reason"},
        {"max-memory", "", "SIZE",
         "a job may use at most SIZE of memory (4G, 512M); past it, or by the metrics' estimate, its rows fail"},
        {"job", "", "K", "run only job K (1-based, in the spec's order) here: what each job's process runs"},
        {"job-metrics", "", "LABEL,...", "with --job: only these metrics of the spec"}}},
      {"merge",
       "DIR|TABLE...",
       "join the outputs of sweep shards (a folder of shard folders too)",
       1,
       kAny,
       {out("DIR"),
        {"spec", "", "SPEC.json", "with --shards: report every result a shard did not deliver, as failed"},
        {"shards", "", "N", "the number of shards the sweep was split into"}}},
      {"plot",
       "TABLE",
       "metric-vs-strength curves per model, one panel per metric (PNG, SVG or PDF)",
       1,
       1,
       {out("FILE"),
        {"normalise", "", "", "scale each curve to [0, 1]"},
        {"log", "", "", "logarithmic value axis"},
        {"metrics", "", "LABEL,...", "only these metrics"}}},
      {"correlate",
       "RESULTS [MOS.csv]",
       "PLCC (after a fit), SROCC, KROCC and RMSE of each metric against subjective scores",
       1,
       2,
       {json_option(),
        csv_option(),
        out("FILE"),
        {"fit", "", "KIND", "logistic (VQEG's 4 parameters, default), gaussian (Lavoue 2011) or none"},
        {"plot", "", "FILE", "also draw each metric against the MOS with the fitted curve"}}},
      {"bench",
       "REF [DIST]",
       "time every metric on one pair (DIST defaults to a Laplacian copy)",
       1,
       2,
       {{"load", "", "", "time reading REF (and DIST): file, parse, build, check, beside CGAL's reader"},
        {"subdivide", "", "N", "subdivide the reference N times (Loop) first"},
        {"metrics", "", "ID,...", "only these metrics"},
        {"repeat", "", "R", "best of R runs"},
        strict_option()}},
  };
  return all;
}

const VerbDecl* find_verb(const std::string& name) {
  for (const VerbDecl& v : verbs())
    if (v.name == name) return &v;
  return nullptr;
}

Arguments parse_arguments(const VerbDecl& verb, const std::vector<std::string>& words, const ParamList* params) {
  return Parser(verb, words, params).parse();
}

std::optional<std::string> first_positional(const VerbDecl& verb, const std::vector<std::string>& words) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    const OptionDecl* o = find_option(verb, words[i]);
    if (o && !o->value.empty())
      ++i;  // its value
    else if (!o && !is_long_option(words[i]) && !(words[i].size() > 1 && words[i][0] == '-'))
      return words[i];
  }
  return std::nullopt;
}

bool asks_for_help(const std::vector<std::string>& words) {
  return std::any_of(words.begin(), words.end(), [](const std::string& w) { return w == "--help" || w == "-h"; });
}

std::string usage_line(const VerbDecl& verb) {
  std::string line = "meshqa " + verb.name + (verb.arguments.empty() ? "" : " " + verb.arguments);
  for (const OptionDecl& o : verb.options)
    if (o.name == "out") line += " " + o.alias + " " + o.value;
  if (verb.plugin != PluginArgument::None) line += " [--PARAMETER VALUE ...]";
  return line + " [options]";
}

std::string parameter_table(const ParamList& specs) {
  if (specs.empty()) return "  none\n";
  std::vector<std::vector<std::string>> rows = {{"  flag", "type", "default", "range", "help"}};
  for (const auto& s : specs) {
    std::string range;
    if (s.type == ParamType::Choice) {
      for (const auto& c : s.choices) range += (range.empty() ? "" : "|") + c;
    } else if (s.min || s.max) {
      range = "[" + (s.min ? format_number(*s.min) : std::string("-inf")) + ", " +
              (s.max ? format_number(*s.max) : std::string("inf")) + "]";
    }
    rows.push_back({"  --" + s.name, type_name(s.type),
                    s.default_for_mesh ? s.default_description : format_value(s.default_value), range,
                    s.help + (s.unit.empty() ? "" : " (" + s.unit + ")")});
  }
  return format_table(rows);
}

std::string verb_help(const VerbDecl& verb, const PluginInfo* plugin, const ParamList* params) {
  std::string text = "usage: " + usage_line(verb) + "\n\n" + verb.summary + "\n\noptions:\n";
  for (const auto* list : {&verb.options, &common_options()})
    for (const OptionDecl& o : *list) {
      std::string left = option_text(o);
      text += left + std::string(left.size() < 26 ? 26 - left.size() : 1, ' ') + o.help + "\n";
    }
  if (plugin && params)
    text += "\nparameters of " + plugin->id + " (" + plugin->name + "):\n" + parameter_table(*params);
  else if (verb.plugin != PluginArgument::None)
    text += "\nEach plugin has its own parameters: meshqa " + verb.name + " PLUGIN --help lists them.\n";
  return text;
}

std::string overview_help() {
  std::string text =
      "meshqa - mesh filters and quality metrics\n\nusage: meshqa VERB ... (meshqa VERB --help for each)\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const VerbDecl& v : verbs()) rows.push_back({"  " + v.name, v.summary});
  text += format_table(rows);
  text +=
      "\n  --version              print the version\n\n"
      "Plugins are found in MESHQA_PLUGIN_PATH (':'-separated), the per-user folder\n"
      "$XDG_DATA_HOME/meshqa/plugins and beside the program (meshqa list shows them).\n"
      "Exit status: 0 on success, 1 on a failure (with a one-line reason on stderr),\n"
      "2 on a usage error, 130 when interrupted.\n";
  return text;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace meshqa::cli
