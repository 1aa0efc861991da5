#include "sim/mujoco_compiled_model.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <list>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace evocpg::sim {
namespace {

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// Compiles an MJCF document held in memory (MuJoCo 2.2 reads models only through its
// virtual file system).
std::shared_ptr<const mjModel> compile(const std::string& mjcf) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "robot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot hold the model in its file system");
  }
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], mjcf.data(), mjcf.size());
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(name, vfs.get(), error.data(), static_cast<int>(error.size()));
  if (model == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error.data());
  return std::shared_ptr<const mjModel>(
      model, [](const mjModel* m) { mj_deleteModel(const_cast<mjModel*>(m)); });
}

// Most recently used first.
class CompiledModels {
 public:
  std::shared_ptr<const mjModel> get(const std::string& mjcf) {
    {
      const std::lock_guard lock(mutex_);
      for (auto it = models_.begin(); it != models_.end(); ++it) {
        if (it->first == mjcf) {
          models_.splice(models_.begin(), models_, it);
          return models_.front().second;
        }
      }
    }
    // Compiled outside the lock, so that walks of other documents do not wait; two threads
    // that compile one document at once both keep a model equal to the other's.
    std::shared_ptr<const mjModel> model = compile(mjcf);
    const std::lock_guard lock(mutex_);
    models_.emplace_front(mjcf, model);
    if (models_.size() > kCompiledMujocoModelsKept) models_.pop_back();
    return model;
  }

  void clear() {
    const std::lock_guard lock(mutex_);
    models_.clear();
  }

 private:
  std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const mjModel>>> models_;
};

CompiledModels& compiled_models() {
  static CompiledModels models;
  return models;
}

}  // namespace

std::shared_ptr<const mjModel> compiled_mujoco_model(const std::string& mjcf) {
  return compiled_models().get(mjcf);
}

void forget_compiled_mujoco_models() {
  compiled_models().clear();
}

}  // namespace evocpg::sim
