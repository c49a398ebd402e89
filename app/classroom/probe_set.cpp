#include "probe_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/glsl_text.hpp"
#include "core/input_file.hpp"
#include "core/paths.hpp"
#include "core/scene_loader.hpp"

namespace whitted::classroom {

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
std::array<double, 4> read_value(const JsonValue& v, ProbeType type) {
    std::array<double, 4> out{0, 0, 0, 0};
    const int n = components(type);
    if (type == ProbeType::Bool) {
        out[0] = v.boolean() ? 1.0 : 0.0;
        return out;
    }
    if (n == 1) {
        out[0] = v.number();
        if (type == ProbeType::Int && out[0] != std::floor(out[0])) v.fail("must be a whole number");
    } else {
        const std::string shape = "an array of " + std::to_string(n) + " numbers";
        const auto items = v.items(shape);
        if (items.size() != static_cast<std::size_t>(n)) v.fail("must be " + shape);
        for (std::size_t c = 0; c < items.size(); ++c) out[c] = items[c].number();
    }
    for (double x : out)
        if (std::abs(x) > 1e30) v.fail("must be a finite number within float range");
    if (type == ProbeType::Unit3) {
        const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        if (len == 0.0) v.fail("a direction must not be (0, 0, 0)");
        for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(c)] /= len;  // in double, then to float once
    }
    return out;
}

// A list of `lo` to `hi` entries, or the failure naming the shape.
std::vector<JsonValue> list(const JsonValue& j, const std::string& key, std::size_t lo, std::size_t hi, const std::string& shape) {
    const auto v = j.find(key);
    if (!v || !v->json().is_array() || v->json().size() < lo || v->json().size() > hi)
        j.file().fail(json_key_path(j.path(), key), "must be " + shape);
    return v->items();
}

// case-counts.json beside the probe files: per probe file, per function
// entry, the number of recorded mistakes failing each case. Optional (a
// missing or stale count leaves file order deciding); the test
// exercise.CaseCounts keeps it current.
void apply_case_counts(const std::filesystem::path& file, std::vector<ProbeFunction>& functions, Inputs& inputs) {
    const std::filesystem::path counts_file = file.parent_path() / "case-counts.json";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(counts_file, ec)) return;
    const JsonFile doc = JsonFile::read(counts_file, "case counts", kMaxTextBytes, inputs);
    const nlohmann::json& counts = doc.json();
    const nlohmann::json* entries = nullptr;
    if (counts.is_object() && counts.contains("files") && counts["files"].is_object() &&
        counts["files"].contains(file.filename().string()))
        entries = &counts["files"][file.filename().string()];
    if (!entries || !entries->is_array() || entries->size() != functions.size()) return;
    for (std::size_t k = 0; k < functions.size(); ++k) {
        const nlohmann::json& per_case = (*entries)[k];
        if (!per_case.is_array() || per_case.size() != functions[k].cases.size()) continue;  // stale: file order decides
        for (std::size_t c = 0; c < per_case.size(); ++c)
            if (per_case[c].is_number_integer()) functions[k].cases[c].shared_by = per_case[c].get<int>();
    }
}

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

std::vector<std::string> told_ids(const JsonValue& j) {
    std::vector<std::string> ids;
    if (auto v = j.find("told"))
        for (const JsonValue& id : v->items("a list of rule ids, like [\"segment\"]")) {
            if (!id.json().is_string() || id.string().empty()) id.fail("must be a rule id (a non-empty string)");
            ids.push_back(id.string());
        }
    return ids;
}

std::vector<ProbeFunction> load_probes(const std::filesystem::path& file, Inputs& inputs) {
    const JsonFile doc = JsonFile::read(file, "probe file", kMaxTextBytes, inputs, display_path(file));
    const std::filesystem::path base = file.parent_path();
    if (!doc.json().is_object() || !doc.json().contains("functions"))
        doc.fail("functions", "missing", "a probe file is { \"functions\": [ ... ] }");
    std::vector<ProbeFunction> out;
    for (const JsonValue& j : doc.root().at("functions").items()) {
        j.object();
        ProbeFunction f{.name = j.at("name").string(), .file = file, .glsl = base / j.at("glsl").string(),
                        .scene = base / j.at("scene").string()};
        for (const JsonValue& arg : list(j, "args", 1, SIZE_MAX, "a list like [\"origin vec3\", \"dist float\"]")) {
            const std::string text = arg.json().is_string() ? arg.string() : "";
            const auto space = text.find(' ');
            ProbeArg pa;
            if (space == std::string::npos || !parse_type(text.substr(space + 1), pa.type))
                arg.fail("must be \"NAME TYPE\" with TYPE float, int, bool, vec2, vec3 or unit3");
            pa.name = text.substr(0, space);
            f.args.push_back(pa);
        }
        for (const JsonValue& res : list(j, "results", 1, kMaxRows, "a list of 1 to " + std::to_string(kMaxRows) + " results")) {
            res.object();
            ProbeResult pr;
            pr.name = res.at("name").string();
            const JsonValue type = res.at("type");
            if (!parse_type(type.string(), pr.type) || pr.type == ProbeType::Unit3) type.fail("must be float, int, bool, vec2 or vec3");
            for (const auto& [k, target] : {std::pair<const char*, double*>{"abs", &pr.abs_tolerance}, {"rel", &pr.rel_tolerance}})
                if (auto v = res.find(k); v && (*target = v->number()) < 0.0) v->fail("must be a number >= 0");
            if (auto when = res.find("when")) {
                pr.when = when->string();
                if (std::none_of(f.results.begin(), f.results.end(),
                                 [&](const ProbeResult& e) { return e.name == pr.when && e.type == ProbeType::Bool; }))
                    when->fail("must name an earlier bool result");
            }
            f.results.push_back(pr);
        }
        for (const JsonValue& cj : list(j, "cases", 1, kMaxCases, "a list of 1 to " + std::to_string(kMaxCases) + " cases")) {
            cj.object();
            const auto args = list(cj, "args", f.args.size(), f.args.size(), "a list of " + std::to_string(f.args.size()) + " values");
            ProbeCase pc;
            for (std::size_t a = 0; a < f.args.size(); ++a) pc.args.push_back(read_value(args[a], f.args[a].type));
            pc.what = cj.at("what").string();
            pc.rule = cj.string("rule", "");
            pc.told = told_ids(cj);
            pc.expect.resize(f.results.size());
            if (cj.has("expect")) {
                const auto expect = list(cj, "expect", f.results.size(), f.results.size(),
                                         "a list of " + std::to_string(f.results.size()) + " values (null for one not stated)");
                for (std::size_t r = 0; r < f.results.size(); ++r)
                    if (!expect[r].json().is_null()) pc.expect[r] = read_value(expect[r], f.results[r].type);
            }
            f.cases.push_back(std::move(pc));
        }
        out.push_back(std::move(f));
    }
    apply_case_counts(file, out, inputs);
    return out;
}

Scene probe_scene(const ProbeFunction& f, Inputs& inputs) {
    Scene scene = load_scene(f.scene, inputs);
    apply_overrides(scene, {.width = static_cast<int>(f.cases.size()), .height = static_cast<int>(f.results.size()), .aa = 1});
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
            // Each value rounded to float first, as the student's function will see it.
            for (int k = 0; k < 4; ++k) s << (k ? "," : "") << float_literal(static_cast<float>(a[static_cast<std::size_t>(k)]));
            s << ")";
            first = false;
        }
    s << ");\n";
    return s.str();
}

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
