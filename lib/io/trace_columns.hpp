#pragma once
// The names of the trace columns (docs/contracts.md#filter-trace-columns,
// docs/contracts.md#manipulator-trace-columns). They are a contract: spelled here once, for the
// writers of both kinds of run and for everything that reads their traces.

#include <string>
#include <string_view>

namespace tss::io::trace_columns {

// The sample time [s], the first column of every trace.
inline constexpr const char* t = "t";

// A bound column: the lower or the upper bound on a quantity ("dx" -> "dx_min", "dx_max").
inline std::string bound_min(std::string_view quantity) { return std::string(quantity) + "_min"; }
inline std::string bound_max(std::string_view quantity) { return std::string(quantity) + "_max"; }

// kind: filter. The reference, the bounds on dx, ddx, dddx, and per filter NAME its output
// NAME.x, NAME.dx, NAME.ddx, NAME.dddx.
inline constexpr const char* r = "r";
inline constexpr const char* dr = "dr";
inline constexpr const char* ddr = "ddr";
inline constexpr const char* x = "x";
inline constexpr const char* dx = "dx";
inline constexpr const char* ddx = "ddx";
inline constexpr const char* dddx = "dddx";
inline std::string of_filter(std::string_view filter, std::string_view quantity) {
  return std::string(filter) + "." + std::string(quantity);
}

// kind: manipulator. The path parameter and the bounds R, S, U on du, ddu, dddu, then per
// joint NUMBER (from 1) QUANTITY.NUMBER, then the TSS's flags.
inline constexpr const char* u_d = "u_d";
inline constexpr const char* u = "u";
inline constexpr const char* du = "du";
inline constexpr const char* ddu = "ddu";
inline constexpr const char* dddu = "dddu";
inline constexpr const char* q_des = "q_des";
inline constexpr const char* q = "q";
inline constexpr const char* q_est = "q_est";
inline constexpr const char* dq_des = "dq_des";
inline constexpr const char* dq = "dq";
inline constexpr const char* dq_est = "dq_est";
inline constexpr const char* ddq_des = "ddq_des";
inline constexpr const char* ddq_est = "ddq_est";
inline constexpr const char* tau = "tau";
inline constexpr const char* dtau = "dtau";
inline constexpr const char* dddq_des = "dddq_des";
inline constexpr const char* bounds_status = "bounds_status";
inline std::string of_joint(std::string_view quantity, long joint_number) {
  return std::string(quantity) + "." + std::to_string(joint_number);
}

}  // namespace tss::io::trace_columns
