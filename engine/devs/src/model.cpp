#include <algorithm>
#include <cxxabi.h>

#include "scn/devs/coupled.hpp"
#include "scn/devs/model.hpp"
#include "scn/devs/port.hpp"

namespace scn::devs {

namespace {
void check_name(const std::string& name, const char* what) {
  if (name.empty() || name.find('.') != std::string::npos) {
    throw NameError(std::string(what) + " name '" + name +
                    "' is invalid: names must be non-empty and contain no '.'");
  }
}
}  // namespace

PortBase::PortBase(Model& owner, std::string name, PortDirection direction, std::type_index type)
    : owner_(&owner), name_(std::move(name)), type_(type), direction_(direction) {
  check_name(name_, "port");
  owner.register_port(*this);
}

std::string PortBase::full_name() const { return owner_->path() + "." + name_; }

Model::Model(std::string name) : name_(std::move(name)) { check_name(name_, "model"); }

Model::~Model() = default;

std::string Model::path() const {
  std::string p = name_;
  for (const Model* m = parent_; m != nullptr; m = m->parent_) p = m->name_ + "." + p;
  return p;
}

void Model::register_port(PortBase& p) {
  if (find_port(p.name()) != nullptr) {
    throw NameError("model '" + path() + "' has two ports named '" + p.name() + "'");
  }
  ports_.push_back(&p);
}

PortBase* Model::find_port(std::string_view name) const noexcept {
  auto it = std::find_if(ports_.begin(), ports_.end(),
                         [&](const PortBase* p) { return p->name() == name; });
  return it == ports_.end() ? nullptr : *it;
}

PortBase& Model::port(std::string_view name) const {
  if (PortBase* p = find_port(name)) return *p;
  std::string known;
  for (const PortBase* p : ports_) known += (known.empty() ? "" : ", ") + p->name();
  throw NameError("model '" + path() + "' has no port '" + std::string(name) + "' (ports: " +
                  (known.empty() ? "none" : known) + ")");
}

void Atomic::delta_conf(Time e) {
  (void)e;
  delta_int();
  delta_ext(0.0);
}

std::string demangle(const char* mangled) {
  int status = 0;
  char* out = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  std::string s = status == 0 && out != nullptr ? out : mangled;
  std::free(out);  // NOLINT: __cxa_demangle allocates with malloc
  return s;
}

}  // namespace scn::devs
