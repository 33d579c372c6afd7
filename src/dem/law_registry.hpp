// Contact laws and binder elements found by name, in one table (law_registry.cpp). A new law is a
// file of its own, one row of the table and its tests; a program (a test, a plugin) may also add a
// row of its own at run time, without touching any source file.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"

namespace asbal::dem {

struct ContactLawEntry {
  std::string name;
  std::function<std::unique_ptr<ContactLaw>()> make;
};

// Adds a row (throws std::invalid_argument if the name is taken); remove_contact_law drops one that
// was added (the built-in rows stay).
void add_contact_law(ContactLawEntry entry);
void remove_contact_law(const std::string& name);

// A row for the lifetime of the object (a test's own law).
class ScopedContactLaw {
 public:
  explicit ScopedContactLaw(ContactLawEntry entry) : name_(entry.name) { add_contact_law(std::move(entry)); }
  ~ScopedContactLaw() { remove_contact_law(name_); }
  ScopedContactLaw(const ScopedContactLaw&) = delete;
  ScopedContactLaw& operator=(const ScopedContactLaw&) = delete;

 private:
  std::string name_;
};

// The binder elements by name ("exact": the Burgers element stepped exactly; "asbal1995": the 1995
// listing's stateless increment). Throws std::invalid_argument naming the known ones.
BinderIntegration binder_element(const std::string& name);
std::vector<std::string> binder_element_names();

// (make_contact_law and contact_law_names, declared in contact_law.hpp, read the same table.)

}  // namespace asbal::dem
