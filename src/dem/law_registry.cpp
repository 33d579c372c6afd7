// The table of contact laws and binder elements.
#include "dem/law_registry.hpp"

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace asbal::dem {

std::unique_ptr<ContactLaw> make_asbal_law();  // contact_law.cpp

namespace {

// The built-in rows: name, factory.
std::vector<ContactLawEntry> built_in_laws() {
  return {
      {"asbal", make_asbal_law},  // the ASBAL compound law (docs/contact-law.md)
  };
}

const std::vector<std::pair<std::string, BinderIntegration>> kBinderElements = {
    {"exact", BinderIntegration::Exact},
    {"asbal1995", BinderIntegration::Asbal1995},
};

struct Table {
  std::mutex m;
  std::vector<ContactLawEntry> rows = built_in_laws();
  std::size_t built_in = rows.size();
};
Table& table() {
  static Table t;
  return t;
}

template <class Rows>
std::string known(const Rows& rows) {
  std::string s;
  for (const auto& r : rows) s += (s.empty() ? "" : ", ") + r.first;
  return s;
}

}  // namespace

void add_contact_law(ContactLawEntry entry) {
  Table& t = table();
  const std::lock_guard<std::mutex> lock(t.m);
  if (entry.name.empty() || !entry.make) throw std::invalid_argument("add_contact_law: a law needs a name and a factory");
  for (const ContactLawEntry& r : t.rows)
    if (r.name == entry.name) throw std::invalid_argument("add_contact_law: '" + entry.name + "' is already a law");
  t.rows.push_back(std::move(entry));
}

void remove_contact_law(const std::string& name) {
  Table& t = table();
  const std::lock_guard<std::mutex> lock(t.m);
  const auto from = t.rows.begin() + static_cast<long>(t.built_in);
  t.rows.erase(std::remove_if(from, t.rows.end(), [&](const ContactLawEntry& r) { return r.name == name; }),
               t.rows.end());
}

std::unique_ptr<ContactLaw> make_contact_law(const std::string& name) {
  Table& t = table();
  const std::lock_guard<std::mutex> lock(t.m);
  std::string names;
  for (const ContactLawEntry& r : t.rows) {
    if (r.name == name) return r.make();
    names += (names.empty() ? "" : ", ") + r.name;
  }
  throw std::invalid_argument("unknown contact law '" + name + "' (known: " + names + ")");
}

std::vector<std::string> contact_law_names() {
  Table& t = table();
  const std::lock_guard<std::mutex> lock(t.m);
  std::vector<std::string> names;
  for (const ContactLawEntry& r : t.rows) names.push_back(r.name);
  return names;
}

BinderIntegration binder_element(const std::string& name) {
  for (const auto& [n, b] : kBinderElements)
    if (n == name) return b;
  throw std::invalid_argument("unknown binder element '" + name + "' (known: " + known(kBinderElements) + ")");
}

std::vector<std::string> binder_element_names() {
  std::vector<std::string> names;
  for (const auto& e : kBinderElements) names.push_back(e.first);
  return names;
}

}  // namespace asbal::dem
