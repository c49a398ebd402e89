#include "probe_set.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/paths.hpp"
#include "core/scene_loader.hpp"
#include "gl/shader_source.hpp"

namespace whitted::classroom {

using nlohmann::json;

namespace {

// The largest probe program: the constants are compiled in, and a few
// thousand of them would slow the compiler more than they would tell.
constexpr std::size_t kMaxCases = 256;
constexpr std::size_t kMaxRows = 8;

int components(ProbeType t) {
    switch (t) {
        case ProbeType::Vec2: return 2;
        case ProbeType::Vec3:
        case ProbeType::Unit3: return 3;
        default: return 1;
    }
}

bool parse_type(const std::string& s, ProbeType& t) {
    static const std::pair<const char*, ProbeType> names[] = {{"float", ProbeType::Float}, {"int", ProbeType::Int},
                                                              {"bool", ProbeType::Bool},   {"vec2", ProbeType::Vec2},
                                                              {"vec3", ProbeType::Vec3},   {"unit3", ProbeType::Unit3}};
    for (const auto& [name, type] : names)
        if (s == name) {
            t = type;
            return true;
        }
    return false;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v == 0.0 ? 0.0 : v);  // no "-0" in messages
    return buf;
}

// "(0, 1, 0)", "0.5", "true": a value as the student would write it.
std::string value_text(ProbeType type, const float* v) {
    if (!std::isfinite(v[0]) || (components(type) > 1 && !std::isfinite(v[1])) || (components(type) > 2 && !std::isfinite(v[2])))
        return "NaN";
    switch (type) {
        case ProbeType::Bool: return v[0] > 0.5f ? "true" : "false";
        case ProbeType::Int: return std::to_string(static_cast<long>(std::lround(v[0])));
        case ProbeType::Float: return number(v[0]);
        default: break;
    }
    std::string s = "(";
    for (int c = 0; c < components(type); ++c) s += (c ? ", " : "") + number(v[c]);
    return s + ")";
}

// How a value for `type` is written in the probe file: a number or an array.
std::array<double, 4> read_value(const json& v, ProbeType type, const std::string& where, const std::string& file) {
    std::array<double, 4> out{0, 0, 0, 0};
    const int n = components(type);
    auto fail = [&](const std::string& why) { throw InputError(file + ": " + where + ": " + why); };
    if (type == ProbeType::Bool) {
        if (!v.is_boolean()) fail("must be true or false");
        out[0] = v.get<bool>() ? 1.0 : 0.0;
        return out;
    }
    if (n == 1) {
        if (!v.is_number()) fail("must be a number");
        out[0] = v.get<double>();
        if (type == ProbeType::Int && out[0] != std::floor(out[0])) fail("must be a whole number");
    } else {
        if (!v.is_array() || v.size() != static_cast<std::size_t>(n)) fail("must be an array of " + std::to_string(n) + " numbers");
        for (int c = 0; c < n; ++c) {
            if (!v[static_cast<std::size_t>(c)].is_number()) fail("must be an array of " + std::to_string(n) + " numbers");
            out[static_cast<std::size_t>(c)] = v[static_cast<std::size_t>(c)].get<double>();
        }
    }
    for (double x : out)
        if (!std::isfinite(x) || std::abs(x) > 1e30) fail("must be a finite number within float range");
    if (type == ProbeType::Unit3) {
        const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        if (len == 0.0) fail("a direction must not be (0, 0, 0)");
        for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(c)] /= len;  // in double, then to float once
    }
    return out;
}

std::string string_of(const json& j, const std::string& key, const std::string& where, const std::string& file, bool required = true) {
    auto it = j.find(key);
    if (it == j.end()) {
        if (required) throw InputError(file + ": " + where + "." + key + ": missing");
        return {};
    }
    if (!it->is_string()) throw InputError(file + ": " + where + "." + key + ": must be a string");
    return it->get<std::string>();
}

}  // namespace

namespace {

// case-counts.json beside the probe files: per probe file, per function
// entry, the number of recorded mistakes failing each case. Optional (a
// missing or stale count leaves file order deciding); the test
// exercise.CaseCounts keeps it current.
void apply_case_counts(const std::filesystem::path& file, std::vector<ProbeFunction>& functions) {
    const std::filesystem::path counts_file = file.parent_path() / "case-counts.json";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(counts_file, ec)) return;
    const json counts = read_json_file(counts_file, "case counts", kMaxTextBytes);
    const json* entries = nullptr;
    if (counts.is_object() && counts.contains("files") && counts["files"].is_object() &&
        counts["files"].contains(file.filename().string()))
        entries = &counts["files"][file.filename().string()];
    if (!entries || !entries->is_array() || entries->size() != functions.size()) return;
    for (std::size_t k = 0; k < functions.size(); ++k) {
        const json& per_case = (*entries)[k];
        if (!per_case.is_array() || per_case.size() != functions[k].cases.size()) continue;  // stale: file order decides
        for (std::size_t c = 0; c < per_case.size(); ++c)
            if (per_case[c].is_number_integer()) functions[k].cases[c].shared_by = per_case[c].get<int>();
    }
}

}  // namespace

std::vector<ProbeFunction> load_probes(const std::filesystem::path& file) {
    const json root = read_json_file(file, "probe file", kMaxTextBytes);
    const std::string name = display_path(file);
    const std::filesystem::path base = file.parent_path();
    if (!root.is_object() || !root.contains("functions") || !root["functions"].is_array())
        throw InputError(name + ": functions: missing; a probe file is { \"functions\": [ ... ] }");
    std::vector<ProbeFunction> out;
    for (std::size_t i = 0; i < root["functions"].size(); ++i) {
        const json& j = root["functions"][i];
        const std::string where = "functions[" + std::to_string(i) + "]";
        if (!j.is_object()) throw InputError(name + ": " + where + ": must be an object");
        ProbeFunction f;
        f.name = string_of(j, "name", where, name);
        f.file = file;
        f.glsl = base / string_of(j, "glsl", where, name);
        f.scene = base / string_of(j, "scene", where, name);
        if (!j.contains("args") || !j["args"].is_array() || j["args"].empty())
            throw InputError(name + ": " + where + ".args: must be a list like [\"origin vec3\", \"dist float\"]");
        for (std::size_t a = 0; a < j["args"].size(); ++a) {
            const std::string key = where + ".args[" + std::to_string(a) + "]";
            const json& arg = j["args"][a];
            std::string text = arg.is_string() ? arg.get<std::string>() : "";
            const auto space = text.find(' ');
            ProbeArg pa;
            if (space == std::string::npos || !parse_type(text.substr(space + 1), pa.type))
                throw InputError(name + ": " + key + ": must be \"NAME TYPE\" with TYPE float, int, bool, vec2, vec3 or unit3");
            pa.name = text.substr(0, space);
            f.args.push_back(pa);
        }
        if (!j.contains("results") || !j["results"].is_array() || j["results"].empty() || j["results"].size() > kMaxRows)
            throw InputError(name + ": " + where + ".results: must be a list of 1 to " + std::to_string(kMaxRows) + " results");
        for (std::size_t r = 0; r < j["results"].size(); ++r) {
            const std::string key = where + ".results[" + std::to_string(r) + "]";
            const json& res = j["results"][r];
            if (!res.is_object()) throw InputError(name + ": " + key + ": must be an object");
            ProbeResult pr;
            pr.name = string_of(res, "name", key, name);
            const std::string type = string_of(res, "type", key, name);
            if (!parse_type(type, pr.type) || pr.type == ProbeType::Unit3)
                throw InputError(name + ": " + key + ".type: must be float, int, bool, vec2 or vec3");
            for (const auto& [k, target] : {std::pair<const char*, double*>{"abs", &pr.abs_tolerance}, {"rel", &pr.rel_tolerance}})
                if (res.contains(k)) {
                    if (!res[k].is_number() || res[k].get<double>() < 0.0)
                        throw InputError(name + ": " + key + "." + k + ": must be a number >= 0");
                    *target = res[k].get<double>();
                }
            pr.when = string_of(res, "when", key, name, false);
            if (!pr.when.empty()) {
                bool found = false;
                for (const auto& earlier : f.results) found = found || (earlier.name == pr.when && earlier.type == ProbeType::Bool);
                if (!found) throw InputError(name + ": " + key + ".when: must name an earlier bool result");
            }
            f.results.push_back(pr);
        }
        if (!j.contains("cases") || !j["cases"].is_array() || j["cases"].empty() || j["cases"].size() > kMaxCases)
            throw InputError(name + ": " + where + ".cases: must be a list of 1 to " + std::to_string(kMaxCases) + " cases");
        for (std::size_t c = 0; c < j["cases"].size(); ++c) {
            const std::string key = where + ".cases[" + std::to_string(c) + "]";
            const json& cj = j["cases"][c];
            if (!cj.is_object() || !cj.contains("args") || !cj["args"].is_array() || cj["args"].size() != f.args.size())
                throw InputError(name + ": " + key + ".args: must hold " + std::to_string(f.args.size()) + " values");
            ProbeCase pc;
            for (std::size_t a = 0; a < f.args.size(); ++a)
                pc.args.push_back(read_value(cj["args"][a], f.args[a].type, key + ".args[" + std::to_string(a) + "]", name));
            pc.what = string_of(cj, "what", key, name);
            pc.rule = string_of(cj, "rule", key, name, false);
            if (const auto t = cj.find("told"); t != cj.end()) {
                if (!t->is_array()) throw InputError(name + ": " + key + ".told: must be a list of rule ids, like [\"segment\"]");
                for (std::size_t k = 0; k < t->size(); ++k) {
                    if (!(*t)[k].is_string() || (*t)[k].get<std::string>().empty())
                        throw InputError(name + ": " + key + ".told[" + std::to_string(k) + "]: must be a rule id (a non-empty string)");
                    pc.told.push_back((*t)[k].get<std::string>());
                }
            }
            pc.expect.resize(f.results.size());
            if (cj.contains("expect")) {
                if (!cj["expect"].is_array() || cj["expect"].size() != f.results.size())
                    throw InputError(name + ": " + key + ".expect: must hold " + std::to_string(f.results.size()) +
                                     " values (null for one not stated)");
                for (std::size_t r = 0; r < f.results.size(); ++r)
                    if (!cj["expect"][r].is_null())
                        pc.expect[r] = read_value(cj["expect"][r], f.results[r].type, key + ".expect[" + std::to_string(r) + "]", name);
            }
            f.cases.push_back(std::move(pc));
        }
        out.push_back(std::move(f));
    }
    apply_case_counts(file, out);
    return out;
}

Scene probe_scene(const ProbeFunction& f) {
    Scene scene = load_scene(f.scene);
    Overrides o;
    o.width = static_cast<int>(f.cases.size());
    o.height = static_cast<int>(f.results.size());
    o.aa = 1;
    apply_overrides(scene, o);
    return scene;
}

std::string probe_defines(const ProbeFunction& f) {
    std::ostringstream s;
    const std::size_t n = f.cases.size() * f.args.size();
    // A stage that is main() itself (exercise 8) becomes an ordinary function
    // the probe does not call: probe_main.glsl #undefs main for its own.
    s << "#define WHITTED_PROBE 1\n"
      << "#define main whitted_stage_main\n"
      << "#define PROBE_CASES " << f.cases.size() << "\n"
      << "#define PROBE_ARGS " << f.args.size() << "\n"
      << "#define PROBE_ROWS " << f.results.size() << "\n"
      << "const vec4 PROBE_ARG[" << n << "] = vec4[" << n << "](";
    bool first = true;
    for (const auto& c : f.cases)
        for (const auto& a : c.args) {
            s << (first ? "" : ",") << "vec4(";
            for (int k = 0; k < 4; ++k) {
                char buf[40];
                // %.9g round-trips a float; the value is rounded to float first,
                // as the student's function will see it.
                std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(a[static_cast<std::size_t>(k)])));
                std::string t = buf;
                if (t.find_first_of(".e") == std::string::npos) t += ".0";
                s << (k ? "," : "") << t;
            }
            s << ")";
            first = false;
        }
    s << ");\n";
    return s.str();
}

namespace {

// `expected(c, r)` gives case c's result r, or nullptr where it has none.
template <class Expected>
ProbeOutcome judge(const ProbeFunction& f, Expected expected, const Image& yours) {
    ProbeOutcome out;
    out.function = f.name;
    out.cases = f.cases.size();
    for (std::size_t c = 0; c < f.cases.size(); ++c) {
        const int x = static_cast<int>(c);
        for (std::size_t r = 0; r < f.results.size(); ++r) {
            const ProbeResult& res = f.results[r];
            if (!res.when.empty()) {
                std::size_t w = 0;
                while (f.results[w].name != res.when) ++w;
                const float* condition = expected(c, w);
                if (condition && !(condition[0] > 0.5f)) continue;
            }
            const float* e = expected(c, r);
            if (!e) continue;
            const float* y = yours.pixel(x, static_cast<int>(r));
            bool bad = false;
            for (int k = 0; k < components(res.type); ++k) {
                if (!std::isfinite(e[k])) continue;  // the reference has no value here: nothing to compare
                if (!std::isfinite(y[k])) {
                    bad = true;
                } else if (res.type == ProbeType::Bool) {
                    bad = bad || ((e[k] > 0.5f) != (y[k] > 0.5f));
                } else if (res.type == ProbeType::Int) {
                    bad = bad || std::lround(e[k]) != std::lround(y[k]);
                } else {
                    const double d = std::abs(static_cast<double>(y[k]) - e[k]);
                    bad = bad || !(d <= res.abs_tolerance + res.rel_tolerance * std::abs(static_cast<double>(e[k])));
                }
            }
            if (!bad) continue;
            const ProbeCase& pc = f.cases[c];
            std::ostringstream m;
            m << f.name << "(";
            for (std::size_t a = 0; a < f.args.size(); ++a) {
                float v[3] = {static_cast<float>(pc.args[a][0]), static_cast<float>(pc.args[a][1]), static_cast<float>(pc.args[a][2])};
                m << (a ? ", " : "") << f.args[a].name << " " << value_text(f.args[a].type, v);
            }
            m << "): " << pc.what << "; " << res.name << ": expected " << value_text(res.type, e) << ", got "
              << value_text(res.type, y);
            if (!pc.rule.empty()) m << ": " << pc.rule;
            out.failures.push_back({c, f.cases[c].shared_by, res.name, m.str()});
            break;  // one result per case: the first that differs
        }
    }
    return out;
}

}  // namespace

ProbeOutcome judge_probe(const ProbeFunction& f, const Image& expected, const Image& yours) {
    return judge(f, [&](std::size_t c, std::size_t r) { return expected.pixel(static_cast<int>(c), static_cast<int>(r)); }, yours);
}

ProbeOutcome judge_expectations(const ProbeFunction& f, const Image& solution) {
    std::vector<float> stated(f.cases.size() * f.results.size() * 4, 0.0f);
    std::vector<bool> has(f.cases.size() * f.results.size(), false);
    for (std::size_t c = 0; c < f.cases.size(); ++c)
        for (std::size_t r = 0; r < f.results.size(); ++r)
            if (const auto& e = f.cases[c].expect[r]) {
                has[c * f.results.size() + r] = true;
                for (int k = 0; k < 4; ++k) stated[(c * f.results.size() + r) * 4 + static_cast<std::size_t>(k)] = static_cast<float>((*e)[static_cast<std::size_t>(k)]);
            }
    return judge(
        f,
        [&](std::size_t c, std::size_t r) -> const float* {
            const std::size_t i = c * f.results.size() + r;
            return has[i] ? &stated[i * 4] : nullptr;
        },
        solution);
}

}  // namespace whitted::classroom
