#include "harness/cases/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

namespace shadecheck {
namespace {

constexpr std::size_t kMaxSweepCases = 10000;  // cases one file may expand to, against typos
constexpr int kIdDigits = 6;                   // significant digits of a swept float in an id ...
constexpr int kMaxIdDigits = 17;               // ... raised up to this until the values differ

constexpr std::string_view kRangeKeys[] = {"from", "to", "steps"};

bool IsRange(const toml::table& table) {
  return table.contains("from") || table.contains("to") || table.contains("steps");
}

// One key of [sweep]: its dotted path and the TOML value listing or ranging its values.
struct SweepEntry {
  std::string path;
  const toml::key* key;
  const toml::node* node;
};

// Flattens [sweep], so that both `"material.shininess" = ...` and `material.shininess = ...`
// (a nested table in TOML) name the key material.shininess.
void CollectSweepEntries(const toml::table& table, const std::string& prefix,
                         std::vector<SweepEntry>* out) {
  for (const auto& [key, node] : table) {
    std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table(); sub != nullptr && !IsRange(*sub)) {
      CollectSweepEntries(*sub, path, out);
    } else {
      out->push_back(SweepEntry{std::move(path), &key, &node});
    }
  }
}

std::string PrintValue(const toml::node& node, int digits) {
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* x = node.as_floating_point()) return FormatNumber(x->get(), digits);
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      out += (i > 0 ? "," : "") + PrintValue((*a)[i], digits);
    }
    return out + "]";
  }
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  std::ostringstream out;
  node.visit([&out](const auto& n) { out << n; });
  return out.str();
}

// Prints the axis' values with as few digits as keeps them apart; equal values are an error.
Result<void> PrintAxis(SweepAxis* axis) {
  for (int digits = kIdDigits; digits <= kMaxIdDigits; ++digits) {
    axis->printed.clear();
    for (const Field& f : axis->values) axis->printed.push_back(PrintValue(*f.node, digits));
    std::set<std::string_view> seen;
    std::size_t repeat = 0;
    for (std::size_t i = 0; i < axis->printed.size() && repeat == 0; ++i) {
      if (!seen.insert(axis->printed[i]).second) repeat = i;
    }
    if (repeat == 0) return {};
    if (digits == kMaxIdDigits) {
      return Fail(At(axis->values[repeat].pos,
                     "sweep '" + axis->path + "' repeats the value " + axis->printed[repeat]));
    }
  }
  return {};
}

// The values of `entry`: an array lists them, a table { from, to, steps } spaces them evenly
// (inclusive); those are made here and kept alive by `owned`.
Result<SweepAxis> ReadAxis(const std::string& path, const SweepEntry& entry,
                           std::vector<std::unique_ptr<toml::node>>* owned) {
  SweepAxis axis{entry.path, {}, {}};
  const SourcePos pos = PosIn(path, entry.node->source());
  const std::string name = "sweep '" + entry.path + "'";
  if (const toml::array* list = entry.node->as_array()) {
    if (list->empty()) return Fail(At(pos, name + " lists no values"));
    const Field whole{entry.node, pos, entry.path};
    for (std::size_t i = 0; i < list->size(); ++i) {
      Field element = Element(whole, i);
      element.name = entry.path;
      axis.values.push_back(std::move(element));
    }
    return axis;
  }
  const toml::table* range = entry.node->as_table();
  if (range == nullptr) {
    return Fail(At(pos, name + " must be an array of values or a table { from, to, steps }, not " +
                            std::string(Describe(*entry.node))));
  }
  SHADECHECK_RETURN_IF_ERROR(CheckKeys(path, *range, kRangeKeys, name));
  for (std::string_view key : kRangeKeys) {
    if (!range->contains(key)) return Fail(At(pos, name + " needs from, to and steps"));
  }
  const auto field = [&](std::string_view key) {
    const toml::node* node = range->get(key);
    return Field{node, PosIn(path, node->source()), name + ": " + std::string(key)};
  };
  auto from = ToNumber(field("from"));
  if (!from) return std::unexpected(from.error());
  auto to = ToNumber(field("to"));
  if (!to) return std::unexpected(to.error());
  auto steps = ToBoundedInt(field("steps"), 2, static_cast<int>(kMaxSweepCases));
  if (!steps) return std::unexpected(steps.error());
  std::vector<double> values;
  bool integral = range->get("from")->is_integer() && range->get("to")->is_integer();
  for (int i = 0; i < *steps; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(*steps - 1);
    values.push_back(std::lerp(*from, *to, t));
    integral = integral && values.back() == std::trunc(values.back());
  }
  for (double x : values) {
    if (integral) {
      owned->push_back(std::make_unique<toml::value<std::int64_t>>(static_cast<std::int64_t>(x)));
    } else {
      owned->push_back(std::make_unique<toml::value<double>>(x));
    }
    axis.values.push_back(Field{owned->back().get(), pos, entry.path});
  }
  return axis;
}

}  // namespace

Result<std::vector<SweepAxis>> ReadSweep(const std::string& path, const toml::table& sweep,
                                         const SweepKeyCheck& check,
                                         std::vector<std::unique_ptr<toml::node>>* owned) {
  std::vector<SweepEntry> entries;
  CollectSweepEntries(sweep, "", &entries);
  std::stable_sort(entries.begin(), entries.end(), [](const SweepEntry& a, const SweepEntry& b) {
    return std::tie(a.key->source().begin.line, a.key->source().begin.column) <
           std::tie(b.key->source().begin.line, b.key->source().begin.column);
  });
  std::vector<SweepAxis> axes;
  std::size_t cases = 1;
  for (const SweepEntry& entry : entries) {
    const SourcePos key_pos = PosIn(path, entry.key->source());
    SHADECHECK_RETURN_IF_ERROR(check(entry.path, key_pos));
    auto axis = ReadAxis(path, entry, owned);
    if (!axis) return std::unexpected(axis.error());
    SHADECHECK_RETURN_IF_ERROR(PrintAxis(&*axis));
    cases *= axis->values.size();
    if (cases > kMaxSweepCases) {
      return Fail(
          At(key_pos, "sweep expands to more than " + std::to_string(kMaxSweepCases) + " cases"));
    }
    axes.push_back(*std::move(axis));
  }
  return axes;
}

std::vector<SweepPoint> ExpandSweep(const std::vector<SweepAxis>& axes) {
  // The cartesian product, the first swept key varying slowest.
  std::vector<SweepPoint> points;
  std::vector<std::size_t> index(axes.size(), 0);
  while (true) {
    SweepPoint point;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      point.overrides.emplace(axes[a].path, axes[a].values[index[a]]);
      point.params.emplace_back(axes[a].path, axes[a].printed[index[a]]);
    }
    points.push_back(std::move(point));
    std::size_t a = axes.size();
    while (a > 0 && ++index[a - 1] == axes[a - 1].values.size()) index[--a] = 0;
    if (a == 0) break;
  }
  return points;
}

}  // namespace shadecheck
