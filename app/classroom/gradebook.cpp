#include "gradebook.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <sstream>

namespace whitted::classroom {

using nlohmann::json;

namespace {

std::string one_line(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\r') continue;
        if (text[i] == '\n') {
            while (!out.empty() && out.back() == ' ') out.pop_back();
            if (!out.empty() && i + 1 < text.size()) out += " / ";
            while (i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\n')) ++i;
            continue;
        }
        out += text[i];
    }
    return out;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", s);
    return buf;
}

std::string cut(const std::string& s, std::size_t n) { return s.size() <= n ? s : s.substr(0, n - 3) + "..."; }

std::string pad(const std::string& s, std::size_t n) { return s.size() >= n ? s + " " : s + std::string(n - s.size(), ' '); }

}  // namespace

const char* result_name(GradedSubmission::Result r) {
    switch (r) {
        case GradedSubmission::Result::Pass: return "pass";
        case GradedSubmission::Result::Fail: return "fail";
        case GradedSubmission::Result::Error: return "error";
    }
    return "error";
}

std::string gradebook_csv(const Gradebook& book) {
    std::ostringstream s;
    s << "student,exercise,file,result,failing,first_hint,seconds\n";
    for (const auto& g : book.graded)
        s << csv_field(g.submission.student) << ',' << g.submission.exercise->id() << ',' << csv_field(g.submission.relative) << ','
          << result_name(g.result) << ',' << csv_field(one_line(g.failing)) << ',' << csv_field(one_line(g.first_hint)) << ','
          << seconds_text(g.seconds) << '\n';
    for (const auto& k : book.skipped)
        s << csv_field(k.student) << ",," << csv_field(k.relative) << ",skipped,," << csv_field(one_line(k.reason)) << ",\n";
    return s.str();
}

json gradebook_json(const Gradebook& book) {
    json rows = json::array();
    for (const auto& g : book.graded)
        rows.push_back({{"student", g.submission.student},
                        {"exercise", g.submission.exercise->number},
                        {"name", g.submission.exercise->name},
                        {"file", g.submission.relative},
                        {"result", result_name(g.result)},
                        {"pass", g.result == GradedSubmission::Result::Pass},
                        {"failing", g.failing},
                        {"first_hint", g.first_hint},
                        {"seconds", g.seconds},
                        {"check", g.check}});
    json skipped = json::array();
    for (const auto& k : book.skipped) skipped.push_back({{"student", k.student}, {"file", k.relative}, {"reason", k.reason}});

    std::map<int, std::pair<const Exercise*, std::array<int, 3>>> per_exercise;
    std::map<std::string, std::array<int, 3>> per_student;
    for (const auto& s : book.students) per_student[s] = {0, 0, 0};
    for (const auto& g : book.graded) {
        auto& e = per_exercise[g.submission.exercise->number];
        e.first = g.submission.exercise;
        e.second[static_cast<int>(g.result)]++;
        per_student[g.submission.student][static_cast<int>(g.result)]++;
    }
    const auto counts = [](const std::array<int, 3>& c) {
        return json{{"passed", c[0]}, {"failed", c[1]}, {"errors", c[2]}, {"total", c[0] + c[1] + c[2]}};
    };
    json exercises = json::array(), students = json::array();
    for (const auto& [n, e] : per_exercise) {
        json j = {{"exercise", n}, {"name", e.first->name}};
        j.update(counts(e.second));
        exercises.push_back(j);
    }
    for (const auto& [name, c] : per_student) {
        json j = {{"student", name}};
        j.update(counts(c));
        students.push_back(j);
    }
    return {{"directory", book.directory}, {"jobs", book.jobs},     {"timeout", book.timeout},
            {"limit", book.limit},         {"seconds", book.seconds}, {"submissions", rows},
            {"skipped", skipped},          {"summary", {{"exercises", exercises}, {"students", students}}}};
}

std::string gradebook_text(const Gradebook& book) {
    std::size_t w = 9;
    for (const auto& s : book.students) w = std::max(w, s.size() + 2);
    std::ostringstream s;
    s << pad("student", w) << pad("exercise", 22) << "result  time    failing: first hint\n";
    for (const auto& g : book.graded) {
        const char* r = g.result == GradedSubmission::Result::Pass ? "PASS" : g.result == GradedSubmission::Result::Fail ? "FAIL" : "ERROR";
        s << pad(g.submission.student, w) << pad(g.submission.exercise->id(), 22) << pad(r, 8) << pad(seconds_text(g.seconds) + " s", 8);
        if (g.result != GradedSubmission::Result::Pass)
            s << cut(g.failing + (g.failing.empty() ? "" : ": ") + one_line(g.first_hint), 110);
        s << "\n";
    }
    const json j = gradebook_json(book);
    s << "\n" << pad("exercise", 22) << "passed\n";
    for (const auto& e : j["summary"]["exercises"]) {
        char id[8];
        std::snprintf(id, sizeof id, "%02d-", e["exercise"].get<int>());
        s << pad(id + e["name"].get<std::string>(), 22) << e["passed"].get<int>() << "/" << e["total"].get<int>();
        if (e["errors"].get<int>() > 0) s << "  (" << e["errors"].get<int>() << " not graded: the check itself failed)";
        s << "\n";
    }
    s << "\n" << pad("student", w) << "passed\n";
    for (const auto& st : j["summary"]["students"]) {
        s << pad(st["student"].get<std::string>(), w) << st["passed"].get<int>() << "/" << st["total"].get<int>();
        if (st["errors"].get<int>() > 0) s << "  (" << st["errors"].get<int>() << " not graded)";
        s << "\n";
    }
    // Files a manifest rule ignores were named by the teacher: counted here,
    // listed in the CSV and JSON; every other skipped file is listed.
    std::size_t ignored = 0, listed = 0;
    for (const auto& k : book.skipped) (k.reason.rfind("ignored by", 0) == 0 ? ignored : listed)++;
    if (listed > 0) {
        s << "\nnot checked (" << listed << "):\n";
        for (const auto& k : book.skipped)
            if (k.reason.rfind("ignored by", 0) != 0) s << "  " << k.relative << ": " << k.reason << "\n";
    }
    if (ignored > 0) s << "\n" << ignored << (ignored == 1 ? " file" : " files") << " ignored by the grade manifest (listed in the gradebook)\n";
    return s.str();
}

}  // namespace whitted::classroom
