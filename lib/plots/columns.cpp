#include "plots/columns.hpp"

namespace tss::plots {

std::span<const double> TraceColumns::operator[](const std::string& name) {
  auto found = cache_.find(name);
  if (found == cache_.end()) {
    found = cache_.emplace(name, trace_.column(trace_.column_index(name))).first;
  }
  return found->second;
}

}  // namespace tss::plots
