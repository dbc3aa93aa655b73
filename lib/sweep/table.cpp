#include "sweep/table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/json.hpp"

namespace tss::sweep {

namespace {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

std::string csv_number(double value) {
  if (std::isnan(value)) return "nan";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

std::string json_number(double value) { return std::isfinite(value) ? csv_number(value) : "null"; }

const char* status_name(RunStatus status) {
  switch (status) {
    case RunStatus::ok: return "ok";
    case RunStatus::failed: return "failed";
    case RunStatus::missing: return "missing";
  }
  return "?";
}

// A CSV field: quoted when it holds a separator, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

const char* figure_name(Figure figure) {
  switch (figure) {
    case Figure::velocity_excess: return "velocity_excess";
    case Figure::acceleration_excess: return "acceleration_excess";
    case Figure::jerk_excess: return "jerk_excess";
    case Figure::torque_excess: return "torque_excess";
    case Figure::torque_rate_excess: return "torque_rate_excess";
    case Figure::motion_time: return "motion_time";
    case Figure::tracking_error: return "tracking_error";
    case Figure::saturated_samples: return "saturated_samples";
  }
  return "?";
}

const char* figure_unit(Figure figure) {
  switch (figure) {
    case Figure::velocity_excess: return "rad/s";
    case Figure::acceleration_excess: return "rad/s^2";
    case Figure::jerk_excess: return "rad/s^3";
    case Figure::torque_excess: return "N m";
    case Figure::torque_rate_excess: return "N m/s";
    case Figure::motion_time: return "s";
    case Figure::tracking_error: return "rad";
    case Figure::saturated_samples: return "samples";
  }
  return "";
}

RunResult read_run_summary(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  RunResult result;
  try {
    const nlohmann::json summary = nlohmann::json::parse(in);
    const nlohmann::json& worst = summary.at("violations").at("max");
    const auto number = [](const nlohmann::json& value) { return value.is_number() ? value.get<double>() : kUnknown; };
    auto& f = result.figures;
    f[static_cast<std::size_t>(Figure::velocity_excess)] = number(worst.at("velocity"));
    f[static_cast<std::size_t>(Figure::acceleration_excess)] = number(worst.at("acceleration"));
    f[static_cast<std::size_t>(Figure::jerk_excess)] = number(worst.at("jerk"));
    f[static_cast<std::size_t>(Figure::torque_excess)] = number(worst.at("torque"));
    f[static_cast<std::size_t>(Figure::torque_rate_excess)] = number(worst.at("torque_rate"));
    f[static_cast<std::size_t>(Figure::motion_time)] = number(summary.at("motion_time"));
    double tracking = 0, saturated = 0;
    for (const auto& e : summary.at("max_tracking_error")) tracking = std::max(tracking, number(e));
    for (const auto& s : summary.at("saturated_samples")) saturated += number(s);
    f[static_cast<std::size_t>(Figure::tracking_error)] = tracking;
    f[static_cast<std::size_t>(Figure::saturated_samples)] = saturated;
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(file.string() + ": not a manipulator summary: " + error.what());
  }
  result.status = RunStatus::ok;
  return result;
}

double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

Statistics statistics(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  Statistics out;
  out.count = static_cast<long>(values.size());
  if (values.empty()) return out;
  std::sort(values.begin(), values.end());
  out.min = values.front();
  out.median = quantile(values, 0.5);
  out.p95 = quantile(values, 0.95);
  out.max = values.back();
  return out;
}

Table::Table(const SweepSpec& spec, const std::filesystem::path& dir)
    : spec_(spec), csv_(dir / "table.csv"), json_(dir / "table.json") {
  std::string header = "index,id,base";
  for (const AxisSpec& axis : spec_.axes) header += std::string(",") + axis_name(axis.axis);
  header += ",status";
  for (std::size_t f = 0; f < kFigureCount; ++f) header += std::string(",") + figure_name(static_cast<Figure>(f));
  csv_.write(header + "\n");
  json_.write("{\"sweep\": " + io::json_escape(spec_.name) + ",\n\"runs\": [");
}

void Table::add(const RunSpec& run, const RunResult& result) {
  std::string line = std::to_string(run.index) + "," + csv_field(run.id) + "," + csv_field(spec_.bases[run.base].name);
  std::string json = std::string(first_row_ ? "\n" : ",\n") + "{\"index\": " + std::to_string(run.index) +
                     ", \"id\": " + io::json_escape(run.id) + ", \"base\": " +
                     io::json_escape(spec_.bases[run.base].name);
  for (std::size_t a = 0; a < spec_.axes.size(); ++a) {
    line += ',';
    line += csv_number(run.values[a]);
    json += std::string(", \"") + axis_name(spec_.axes[a].axis) + "\": " + json_number(run.values[a]);
  }
  line += std::string(",") + status_name(result.status);
  json += std::string(", \"status\": \"") + status_name(result.status) + "\"";
  if (!result.message.empty()) json += ", \"message\": " + io::json_escape(result.message);
  for (std::size_t f = 0; f < kFigureCount; ++f) {
    line += ',';
    line += csv_number(result.figures[f]);
    json += std::string(", \"") + figure_name(static_cast<Figure>(f)) + "\": " + json_number(result.figures[f]);
  }
  csv_.write(line + "\n");
  json_.write(json + "}");
  first_row_ = false;
  if (result.status == RunStatus::failed) failed_.push_back(run.id + ": " + result.message);
  if (result.status == RunStatus::missing) missing_.push_back(run.id);
  kept_.push_back({run.base, run.values, result.figures});
}

std::vector<std::filesystem::path> Table::finish() {
  io::JsonWriter stats;
  stats.begin_object();
  const auto write_group = [&](const std::string& key, long base) {
    stats.begin_object(key);
    long runs = 0;
    for (const Kept& k : kept_) runs += base < 0 || k.base == static_cast<std::size_t>(base);
    stats.value("runs", runs);
    for (std::size_t f = 0; f < kFigureCount; ++f) {
      std::vector<double> values;
      for (const Kept& k : kept_) {
        if (base < 0 || k.base == static_cast<std::size_t>(base)) values.push_back(k.figures[f]);
      }
      const Statistics s = statistics(std::move(values));
      stats.begin_object(figure_name(static_cast<Figure>(f)));
      stats.value("count", s.count);
      stats.value("min", s.count > 0 ? s.min : kUnknown);
      stats.value("median", s.count > 0 ? s.median : kUnknown);
      stats.value("p95", s.count > 0 ? s.p95 : kUnknown);
      stats.value("max", s.count > 0 ? s.max : kUnknown);
      stats.end_object();
    }
    stats.end_object();
  };
  for (std::size_t b = 0; b < spec_.bases.size(); ++b) write_group(spec_.bases[b].name, static_cast<long>(b));
  if (spec_.bases.size() > 1) write_group("all", -1);
  stats.end_object();
  const auto list = [](const std::vector<std::string>& ids) {
    std::string out = "[";
    for (std::size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + io::json_escape(ids[i]);
    return out + "]";
  };
  std::vector<std::string> failed_ids;
  for (const std::string& entry : failed_) failed_ids.push_back(entry.substr(0, entry.find(": ")));
  json_.write("\n],\n\"failed\": " + list(failed_ids) + ",\n\"missing\": " + list(missing_) +
              ",\n\"statistics\": " + stats.str() + "\n}\n");
  csv_.commit();
  json_.commit();
  return {csv_.target(), json_.target()};
}

}  // namespace tss::sweep
