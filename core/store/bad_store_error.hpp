#pragma once

#include <stdexcept>

namespace evocpg::store {

// A run store that cannot be used as asked: missing, damaged, of a newer schema, or of
// another config. Bad input (exit status 2); whatever raised it has not written to the store.
class BadStoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace evocpg::store
