#include "check_process.hpp"

#include "core/number_text.hpp"

namespace whitted::classroom {

namespace fs = std::filesystem;

// The check's descriptor for its result (fd 3 is the report folder).
constexpr int kResultFd = 4;

ChildCommand check_command(const CheckRequest& r) {
    ChildCommand c{.program = "/proc/self/exe",
                   .argv = {"whitted", "check", std::to_string(r.exercise->number), fs::absolute(r.file).string(), "--out",
                            r.out.string(), "--out-fd", "3", "--result-fd", std::to_string(kResultFd), "--include-root",
                            fs::absolute(r.include_root).string(), "--timeout", significant(r.timeout, 17), "--backend", r.backend},
                   .limit_seconds = r.limit,
                   .result_fd = kResultFd};
    if (!r.manifest.empty()) c.argv.insert(c.argv.end(), {"--exercises", fs::absolute(r.manifest).string()});
    return c;
}

int fresh_report_folder(const OutputTree& folder, const Exercise& exercise) {
    folder.remove_file("report.txt");
    for (const auto& v : exercise.views)
        for (const char* suffix : {"-yours.png", "-solution.png", "-diff.png"}) folder.remove_file(v.name + suffix);
    return folder.duplicate_for_child();
}

std::optional<CheckResult> check_result(const ChildOutcome& outcome) {
    if (outcome.end != ChildOutcome::End::Exited || outcome.result.empty()) return std::nullopt;
    nlohmann::json j = nlohmann::json::parse(outcome.result, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || !j.contains("pass") || !j["pass"].is_boolean()) return std::nullopt;
    const auto text = [&](const char* key) { return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string(); };
    CheckResult r;
    if (j.contains("status") && j["status"].is_number_integer()) r.refused_with = j["status"].get<int>();
    r.pass = j["pass"].get<bool>();
    r.failing = text("failing");
    r.first_hint = text("first_hint");
    if (j.contains("warnings") && j["warnings"].is_array())
        for (const auto& w : j["warnings"])
            if (w.is_string()) r.warnings.push_back(w.get<std::string>());
    for (const char* part : {"probes", "views"})
        if (j.contains(part) && j[part].is_array())
            for (const auto& p : j[part])
                if (p.is_object() && p.contains("pass") && p["pass"].is_boolean() && p["pass"].get<bool>()) ++r.parts_passed;
    r.report = std::move(j);
    return r;
}

}  // namespace whitted::classroom
