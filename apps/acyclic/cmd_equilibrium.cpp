// acyclic equilibrium CASES.json: robust static equilibrium (LP (10)/(11)) of every case of a
// file in the format of docs/equilibrium.md ("CLI"); one JSON line per case on stdout.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"
#include "commands.hpp"

namespace acyclic::cli {
namespace {

using nlohmann::json;

struct CaseReader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(file, field, what);
  }

  const json& member(const json& obj, const std::string& key, const std::string& field) const {
    if (!obj.is_object()) fail(field, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(field + "." + key, "missing field");
    return *it;
  }
  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "expected a finite number");
    return v;
  }
  Vec3 vec3(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected an array of 3 finite numbers");
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      if (!j[i].is_number() || !std::isfinite(j[i].get<double>())) fail(field, "expected an array of 3 finite numbers");
      v[i] = j[i].get<double>();
    }
    return v;
  }
};

int runEquilibrium(const std::string& file, const std::string& backendName) {
  const EquilibriumBackend backend = backendFromString(backendName);
  json doc;
  try {
    doc = json::parse(readFile(file));
  } catch (const json::exception& e) {  // syntax errors, NaN literals, 1e999 overflow
    throw InputError(file, "", std::string("invalid JSON: ") + e.what());
  }
  const CaseReader r{file};
  const json* cases = &doc;
  if (doc.is_object()) cases = &r.member(doc, "cases", "");
  if (!cases->is_array()) r.fail("cases", "expected an array of cases");

  StaticEquilibrium eq;
  EquilibriumResult result;
  std::string out;
  for (std::size_t i = 0; i < cases->size(); ++i) {
    const json& c = (*cases)[i];
    const std::string f = "cases[" + std::to_string(i) + "]";
    if (!c.is_object()) r.fail(f, "expected an object");
    const json& id = r.member(c, "id", f);
    if (!id.is_number_integer() && !id.is_string()) r.fail(f + ".id", "expected an integer or a string");
    EquilibriumRequest req;
    req.backend = backend;
    req.mass = r.number(r.member(c, "mass", f), f + ".mass");
    const double mu = r.number(r.member(c, "mu", f), f + ".mu");
    req.com = r.vec3(r.member(c, "com", f), f + ".com");
    if (c.contains("gravity")) req.gravity = r.vec3(c["gravity"], f + ".gravity");
    int generators = 4;
    if (c.contains("generators_per_contact")) {
      if (!c["generators_per_contact"].is_number_integer())
        r.fail(f + ".generators_per_contact", "expected an integer");
      // Range-checked as a 64-bit value: get<int>() would wrap 4294967300 to 4.
      const json& g = c["generators_per_contact"];
      const long long v =
          g.is_number_unsigned() && g.get<std::uint64_t>() > 1000000ULL ? 1000000LL : g.get<long long>();
      if (v < 3 || v > 64) r.fail(f + ".generators_per_contact", "expected an integer in [3, 64], got " + g.dump());
      generators = static_cast<int>(v);
    }
    const json& contacts = r.member(c, "contacts", f);
    if (!contacts.is_array()) r.fail(f + ".contacts", "expected an array of {p, n}");
    std::string field = f;
    try {
      ContactSet cs(generators);
      for (std::size_t k = 0; k < contacts.size(); ++k) {
        field = f + ".contacts[" + std::to_string(k) + "]";
        const Vec3 p = r.vec3(r.member(contacts[k], "p", field), field + ".p");
        const Vec3 n = r.vec3(r.member(contacts[k], "n", field), field + ".n");
        if (!(mu > 0.0)) field = f;  // a bad mu is the case's field, not the contact's
        cs.addPoint(p, n, mu);
      }
      field = f;
      eq.setContacts(cs);
      eq.solve(req, result);
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;
      throw InputError(file, field + (e.field().empty() ? "" : "." + e.field()), e.message());
    }
    nlohmann::ordered_json line = {{"id", id},
                                   {"b0", result.b0},
                                   {"robustness", result.robustness},
                                   {"equilibrium", result.equilibrium},
                                   {"status", toString(result.status)}};
    out += line.dump();  // non-finite b0 (infeasible/unbounded) prints as null
    out += '\n';
  }
  // Printed only once the whole file is known to be valid: no partial output before exit 2.
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace

void registerEquilibrium(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("equilibrium", "Robust static equilibrium of contact cases (JSON)");
  static std::string file, backend = "dense";
  sub->add_option("CASES", file,
                  "cases file (JSON, docs/equilibrium.md: {\"cases\": [{id, mass, mu, com, contacts}, ...]})")
      ->required();
  sub->add_option("--backend", backend, "LP solver: dense (default), clp or clp_dual");
  sub->footer(
      "Prints one JSON line per case: {\"id\", \"b0\" (N, min generator force), \"robustness\" (r = k b0, N, "
      "hpp-centroidal-dynamics' value, what the paper's thresholds refer to), \"equilibrium\", \"status\"}. "
      "b0 is null when the LP is infeasible (-inf) or unbounded (+inf). Exit 2 on malformed input.");
  sub->callback([&run]() { run = []() { return runEquilibrium(file, backend); }; });
}

}  // namespace acyclic::cli
