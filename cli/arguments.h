// SPDX-License-Identifier: GPL-3.0-or-later
// The command line of every verb, declared as data: its positionals, its options,
// and for `filter` and `metric` the plugin parameters (--NAME VALUE, from the
// plugin's declaration). One parser makes every verb strict alike (an unknown
// option is a usage error), and `meshqa VERB --help` is generated from the same
// declaration.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "meshqa/error.h"
#include "meshqa/parameters.h"
#include "meshqa/plugin.h"

namespace meshqa::cli {

// A mistake on the command line: exit status 2, with the verb's usage.
class UsageError : public Error {
 public:
  using Error::Error;
};

struct OptionDecl {
  std::string name;   // long name without the dashes: "out"
  std::string alias;  // short form with its dash ("-o"), or empty
  std::string value;  // placeholder of its value ("DIR"); empty for a flag
  std::string help;
};

enum class PluginArgument { None, Filter, Metric };

struct VerbDecl {
  std::string name;
  std::string arguments;  // "PLUGIN IN" for the usage line
  std::string summary;
  std::size_t min_positionals = 0;
  std::size_t max_positionals = 0;               // SIZE_MAX: any number
  std::vector<OptionDecl> options;               // the verb's own; --quiet, --threads and --help are common to all
  PluginArgument plugin = PluginArgument::None;  // the first positional names one; its parameters are options
};

struct Arguments {
  std::vector<std::string> positionals;
  std::map<std::string, std::string> values;      // options with a value, by long name
  std::set<std::string> flags;                    // options without one, by long name
  std::map<std::string, std::string> parameters;  // plugin parameters as text, for resolve_parameters
  bool help = false;

  bool flag(const std::string& name) const { return flags.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  bool quiet() const { return flag("quiet"); }
  std::optional<int> threads() const;
};

// The verbs, in the order `meshqa --help` lists them.
const std::vector<VerbDecl>& verbs();
const VerbDecl* find_verb(const std::string& name);

// \throw UsageError for an unknown option, a missing value or argument, too many
// arguments (not when --help was asked). `params` are the plugin's, when the verb
// takes one and it was found.
Arguments parse_arguments(const VerbDecl& verb, const std::vector<std::string>& words, const ParamList* params);

// The first positional word (for `filter` and `metric`: the plugin id), found
// before the plugin's parameters are known; options before it are skipped.
std::optional<std::string> first_positional(const VerbDecl& verb, const std::vector<std::string>& words);
bool asks_for_help(const std::vector<std::string>& words);

// "meshqa filter PLUGIN IN -o OUT [options]", the options and, when given, the
// plugin's parameters.
std::string verb_help(const VerbDecl& verb, const PluginInfo* plugin = nullptr, const ParamList* params = nullptr);
std::string usage_line(const VerbDecl& verb);
// `meshqa --help`: every verb with its summary.
std::string overview_help();

// Text tables of the parameters, shared by `help` and `VERB --help`.
std::string parameter_table(const ParamList& specs);

// "a,b,,c" → {"a", "b", "c"}: the items of a comma-separated option.
std::vector<std::string> split_list(const std::string& text);

}  // namespace meshqa::cli
