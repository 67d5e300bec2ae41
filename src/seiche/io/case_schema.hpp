#pragma once
// The case-file schema as data: every key with its type, default, unit, bounds and meaning.
// The parser validates against it and docs/case-reference.md is generated from it, so the
// documentation cannot drift from what the parser accepts.

#include <optional>
#include <string>
#include <vector>

namespace seiche {

// Expression, ExpressionArray: numbers or strings that are expressions of x, y, z (io/expression.hpp).
enum class ValueType { Boolean, Integer, Real, String, RealArray, StringArray, TableArray, Expression, ExpressionArray };

struct KeySpec {
  std::string path;           // "sph.dp", "geometry[].min", "probes.pressure[].name"
  ValueType type;
  std::string default_text;   // shown in docs; empty when the key is required or has no default
  std::string unit;           // SI unit, "-" for dimensionless, "" for text
  std::string doc;            // one or two sentences
  std::vector<std::string> choices;  // allowed strings (String, StringArray)
  std::optional<double> greater_than, at_least, at_most;  // numeric bounds
  bool required = false;
  bool dimension_sized = false;  // arrays with one value per dimension
};

const std::vector<KeySpec>& case_schema();

// nullptr when the path (with indices written as []) is not in the schema.
const KeySpec* find_key_spec(const std::string& spec_path);

// True when some key lies below `spec_path` (so it names a table).
bool is_table_path(const std::string& spec_path);

// "geometry[3].min" -> "geometry[].min"
std::string spec_path_of(const std::string& instance_path);

// The Markdown reference of every key, grouped by table.
std::string case_reference_markdown();

}  // namespace seiche
