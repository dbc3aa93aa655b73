#pragma once
// Owning handles for MuJoCo's mjModel and mjData (freed with mj_deleteModel / mj_deleteData),
// and model loading that reports MuJoCo's own error text.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace tss::mujoco_model {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Throws std::runtime_error with MuJoCo's message when the file is missing or invalid.
inline ModelPtr load_model(const std::filesystem::path& file) {
  char error[1000] = "";
  ModelPtr model(mj_loadXML(file.c_str(), nullptr, error, sizeof error));
  if (!model) throw std::runtime_error(error[0] != '\0' ? error : "MuJoCo could not load the model");
  return model;
}

inline ModelPtr copy_model(const mjModel& model) {
  ModelPtr copy(mj_copyModel(nullptr, &model));
  if (!copy) throw std::runtime_error("MuJoCo could not copy the model");
  return copy;
}

inline DataPtr make_data(const mjModel& model) {
  DataPtr data(mj_makeData(&model));
  if (!data) throw std::runtime_error("MuJoCo could not allocate mjData");
  return data;
}

}  // namespace tss::mujoco_model
