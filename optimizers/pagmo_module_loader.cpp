#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "core/data/module_file.hpp"
#include "optimizers/pagmo_module.hpp"

namespace evocpg {

namespace {

const PagmoModule& open_pagmo_module() {
  const std::string file = module_file("evocpg_pagmo.so").string();
  // Never closed: the optimisers it makes, and their code, live as long as the process.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw std::runtime_error("cannot open " + file + ": " + std::string(dlerror()));
  }
  using Entry = const PagmoModule* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "evocpg_pagmo_module"));
  if (entry == nullptr) throw std::runtime_error(file + " is no evocpg pagmo module");
  const PagmoModule* module = entry();
  if (std::string(module->version) != EVOCPG_PACKAGE_VERSION) {
    throw std::runtime_error(file + " is of evocpg " + module->version + ", this program of " +
                             EVOCPG_PACKAGE_VERSION);
  }
  return *module;
}

}  // namespace

const PagmoModule& pagmo_module() {
  static const PagmoModule& module = open_pagmo_module();
  return module;
}

}  // namespace evocpg
