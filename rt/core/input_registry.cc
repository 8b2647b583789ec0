#include "rt/core/input_registry.h"

namespace moth::rt {

bool InputRegistry::contains(const std::string& name) const noexcept {
  for (const auto& slot : slots_) {
    if (slot->name() == name) return true;
  }
  return false;
}

std::vector<std::string> InputRegistry::names() const {
  std::vector<std::string> out;
  out.reserve(slots_.size());
  for (const auto& slot : slots_) out.push_back(slot->name());
  return out;
}

void InputRegistry::check_new(const std::string& name) const {
  if (frozen()) throw std::logic_error("input '" + name + "' registered after configure");
  if (name.empty()) throw std::invalid_argument("input: the name must not be empty");
  if (contains(name)) throw std::invalid_argument("input '" + name + "' registered twice");
}

detail::InputSlotBase& InputRegistry::find_for_writer(const std::string& name,
                                                      std::type_index type) const {
  if (!frozen()) {
    throw std::logic_error("input '" + name +
                           "': writers are handed out after configure (the slots are fixed then)");
  }
  for (const auto& slot : slots_) {
    if (slot->name() != name) continue;
    if (slot->type() != type) {
      throw std::invalid_argument("input '" + name + "' holds another type than the writer's");
    }
    return *slot;
  }
  std::string known;
  for (const auto& slot : slots_) known += (known.empty() ? "" : ", ") + slot->name();
  throw std::invalid_argument("no input '" + name + "' (registered: " +
                              (known.empty() ? std::string("none") : known) + ")");
}

}  // namespace moth::rt
