#include "gradebook.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "check_process.hpp"
#include "core/number_text.hpp"
#include "core/printable.hpp"

namespace whitted::classroom {

using nlohmann::json;

namespace {

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", s);
    return buf;
}

std::string score_text(const GradedSubmission& g) {
    if (g.result == GradedSubmission::Result::Error || g.total <= 0) return "";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(g.passed) / g.total);
    return buf;
}

std::string pad(const std::string& s, std::size_t n) { return s.size() >= n ? s + " " : s + std::string(n - s.size(), ' '); }

std::string verdict_word(GradedSubmission::Result r) {
    return r == GradedSubmission::Result::Pass ? "PASS" : r == GradedSubmission::Result::Fail ? "FAIL" : "ERROR";
}

std::string count(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

bool ignored_by_manifest(const SkippedFile& k) { return k.reason.rfind("ignored by", 0) == 0; }

// 64-bit FNV-1a: a short, stable tag for a name too long for a folder.
std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

// What a check that left no result wrote last on stderr (a sanitizer's
// report, a driver's abort), cut to a length a gradebook row can hold.
std::string last_words(const std::string& err) {
    std::string text = err;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    if (text.size() > 4000) text = "..." + text.substr(text.size() - 4000);
    return text;
}

}  // namespace

const char* result_name(GradedSubmission::Result r) {
    switch (r) {
        case GradedSubmission::Result::Pass: return "pass";
        case GradedSubmission::Result::Fail: return "fail";
        case GradedSubmission::Result::Error: return "error";
    }
    return "error";
}

std::string student_folder(const std::string& student) {
    std::string out;
    for (std::size_t i = 0; i < student.size(); ++i) {
        const auto c = static_cast<unsigned char>(student[i]);
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
                           (c == '.' && i > 0);
        if (plain) {
            out += static_cast<char>(c);
        } else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        }
    }
    if (out.empty()) out = "%";
    if (out.size() > 200) {
        char tag[24];
        std::snprintf(tag, sizeof tag, "~%016llx", static_cast<unsigned long long>(fnv1a(student)));
        out = out.substr(0, 180) + tag;
    }
    return out;
}

std::string first_line(const std::string& text) {
    // Line by line, without blank ones; a line that ends with ':' ("...:
    // the shader does not compile:") announces the next, which joins it: the
    // compiler's first message is the line that matters.
    std::string line;
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t end = text.find_first_of("\r\n", at);
        if (end == std::string::npos) end = text.size();
        std::string part = text.substr(at, end - at);
        at = end + 1;
        while (!part.empty() && part.back() == ' ') part.pop_back();
        while (!part.empty() && part.front() == ' ') part.erase(part.begin());
        if (part.empty()) continue;
        line += (line.empty() ? "" : " ") + part;
        if (line.back() != ':') break;
    }
    return line;
}

std::string verdict_line(const GradedSubmission& g) {
    std::string line = verdict_word(g.result) + "  " + escaped_name(g.failing) + (g.failing.empty() ? "" : ": ") +
                       printable(g.first_hint, /*keep_newlines=*/true);
    for (const auto& note : g.notes) line += "\nNOTE  " + printable(note);
    return line;
}

std::string gradebook_csv(const Gradebook& book) {
    std::ostringstream s;
    s << "student,exercise,verdict,score,passed,total,failing,first_line,file,report,seconds,notes\n";
    for (const auto& g : book.graded) {
        const bool error = g.result == GradedSubmission::Result::Error;
        s << csv_cell(escaped_name(g.submission.student)) << ',' << g.submission.exercise->id() << ',' << result_name(g.result) << ','
          << score_text(g) << ',' << (error ? "" : std::to_string(g.passed)) << ',' << g.total << ','
          << csv_cell(escaped_name(g.failing)) << ',' << csv_cell(escaped_name(first_line(g.first_hint))) << ','
          << csv_cell(escaped_name(g.submission.relative)) << ',' << csv_cell(escaped_name(g.report)) << ',' << seconds_text(g.seconds)
          << ',' << csv_cell(escaped_name(joined(g.notes, " | "))) << '\n';
    }
    return s.str();
}

std::string skipped_csv(const Gradebook& book) {
    std::ostringstream s;
    s << "student,file,reason\n";
    for (const auto& k : book.skipped)
        s << csv_cell(escaped_name(k.student)) << ',' << csv_cell(escaped_name(k.relative)) << ',' << csv_cell(escaped_name(k.reason))
          << '\n';
    return s.str();
}

json gradebook_json(const Gradebook& book) {
    json rows = json::array();
    for (const auto& g : book.graded) {
        const bool error = g.result == GradedSubmission::Result::Error;
        rows.push_back({{"student", escaped_name(g.submission.student)},
                        {"exercise", g.submission.exercise->number},
                        {"name", g.submission.exercise->name},
                        {"file", escaped_name(g.submission.relative)},
                        {"result", result_name(g.result)},
                        {"pass", g.result == GradedSubmission::Result::Pass},
                        {"score", error || g.total <= 0 ? json(nullptr) : json(static_cast<double>(g.passed) / g.total)},
                        {"passed", error ? json(nullptr) : json(g.passed)},
                        {"total", g.total},
                        {"failing", escaped_name(g.failing)},
                        {"first_hint", escaped_name(g.first_hint)},
                        {"report", escaped_name(g.report)},
                        {"seconds", g.seconds},
                        {"notes", [&] {
                             json n = json::array();
                             for (const auto& note : g.notes) n.push_back(escaped_name(note));
                             return n;
                         }()},
                        {"check", g.check}});
    }
    json skipped = json::array();
    for (const auto& k : book.skipped)
        skipped.push_back({{"student", escaped_name(k.student)}, {"file", escaped_name(k.relative)}, {"reason", escaped_name(k.reason)}});

    std::map<int, std::pair<const Exercise*, std::array<int, 3>>> per_exercise;
    std::map<std::string, std::array<int, 3>> per_student;
    for (const auto& s : book.students) per_student[s] = {0, 0, 0};
    std::array<std::size_t, 3> results{0, 0, 0};
    std::set<std::string> with_row;
    for (const auto& g : book.graded) {
        auto& e = per_exercise[g.submission.exercise->number];
        e.first = g.submission.exercise;
        e.second[static_cast<int>(g.result)]++;
        per_student[g.submission.student][static_cast<int>(g.result)]++;
        results[static_cast<std::size_t>(g.result)]++;
        with_row.insert(g.submission.student);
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
        json j = {{"student", escaped_name(name)}};
        j.update(counts(c));
        students.push_back(j);
    }
    const json totals = {{"students", per_student.size()},
                         {"students_graded", with_row.size()},
                         {"entries", book.graded.size() + book.skipped.size()},
                         {"graded", book.graded.size()},
                         {"skipped", book.skipped.size()},
                         {"passed", results[0]},
                         {"failed", results[1]},
                         {"errors", results[2]}};
    return {{"directory", escaped_name(book.directory)},
            {"jobs", book.jobs},
            {"timeout", book.timeout},
            {"limit", book.limit},
            {"seconds", book.seconds},
            {"submissions", rows},
            {"skipped", skipped},
            {"summary", {{"counts", totals}, {"exercises", exercises}, {"students", students}}}};
}

std::string gradebook_text(const Gradebook& book, const std::string& out_shown) {
    std::size_t w = 9;
    for (const auto& s : book.students) w = std::max(w, escaped_name(s).size() + 2);
    w = std::min<std::size_t>(w, 40);
    std::ostringstream s;
    s << pad("student", w) << pad("exercise", 22) << "verdict  score  time    failing: first line\n";
    const std::string indent(w + 22 + 9 + 7 + 8, ' ');
    for (const auto& g : book.graded) {
        const std::string score = score_text(g);
        s << pad(escaped_name(g.submission.student), w) << pad(g.submission.exercise->id(), 22) << pad(verdict_word(g.result), 9)
          << pad(score.empty() ? "-" : score.substr(0, 4), 7) << pad(seconds_text(g.seconds) + " s", 8);
        if (g.result != GradedSubmission::Result::Pass) {
            s << escaped_name(g.failing) << (g.failing.empty() ? "" : ": ") << escaped_name(first_line(g.first_hint));
            if (!g.report.empty()) s << "\n" << indent << "report: " << printable(out_shown) << "/" << escaped_name(g.report);
        }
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
        if (st["total"].get<int>() == 0) s << "  (nothing graded: see skipped.csv)";
        s << "\n";
    }
    // Files a manifest rule ignores were named by the teacher: counted here,
    // listed in skipped.csv; every other skipped entry is listed (the first
    // 50: a prank of thousands stays readable).
    std::size_t ignored = 0, listed = 0;
    for (const auto& k : book.skipped) (ignored_by_manifest(k) ? ignored : listed)++;
    if (listed > 0) {
        s << "\nnot graded (" << listed << "):\n";
        std::size_t shown = 0;
        for (const auto& k : book.skipped) {
            if (ignored_by_manifest(k)) continue;
            if (++shown > 50) break;
            s << "  " << escaped_name(k.relative) << ": " << escaped_name(k.reason) << "\n";
        }
        if (listed > 50) s << "  ... and " << listed - 50 << " more in skipped.csv\n";
    }
    if (ignored > 0) s << "\n" << count(ignored, "file", "files") << " ignored by the grade manifest (listed in skipped.csv)\n";
    const json& c = j["summary"]["counts"];
    s << "\n"
      << count(c["students"].get<std::size_t>(), "student", "students") << " (" << c["students_graded"].get<std::size_t>()
      << " with a graded row); " << count(c["entries"].get<std::size_t>(), "entry", "entries") << ": "
      << c["graded"].get<std::size_t>() << " graded (" << c["passed"].get<std::size_t>() << " passed, " << c["failed"].get<std::size_t>()
      << " failed, " << count(c["errors"].get<std::size_t>(), "error", "errors") << "), " << c["skipped"].get<std::size_t>()
      << " skipped\n";
    return s.str();
}

// What one check's process said, as a gradebook row.
GradedSubmission grade_outcome(const Submission& sub, const ChildOutcome& o, double limit) {
    GradedSubmission g{.submission = sub, .total = static_cast<int>(sub.exercise->probes.size() + sub.exercise->views.size()),
                       .seconds = o.seconds};
    using R = GradedSubmission::Result;
    // The row's verdict, what failed and the first hint: the row.
    const auto verdict = [&g](R result, std::string failing, std::string hint) {
        g.result = result;
        g.failing = std::move(failing);
        g.first_hint = std::move(hint);
        return g;
    };
    switch (o.end) {
        case ChildOutcome::End::NotStarted: return verdict(R::Error, "not started", o.start_error);
        case ChildOutcome::End::TimedOut:
            return verdict(R::Fail, "time limit",
                           "the check did not finish within " + significant(limit, 6) +
                               " s and was stopped (a loop that never ends, or a shader that takes too long to compile or run)");
        case ChildOutcome::End::Signalled:
            return verdict(R::Fail, "crash", "the check " + how_it_ended(o, limit) + (o.err.empty() ? "" : ": " + last_words(o.err)));
        case ChildOutcome::End::Exited: break;
    }
    // The check's result: its verdict, or why it could not judge (status 1:
    // the file; 3: the machine). None: it refused its command line (2).
    const std::optional<CheckResult> result = check_result(o);
    const std::string said = result ? result->first_hint : o.err.empty() ? std::string() : last_words(o.err);
    if (result && !result->refused_with && (o.exit_status == 0 || o.exit_status == 1)) {
        g.check = result->report;
        if (result->pass != (o.exit_status == 0))
            return verdict(R::Error, "check", "the check's report and its exit status disagree (whitted's bug; please report it)");
        g.notes = result->warnings;
        g.passed = result->parts_passed;
        return verdict(result->pass ? R::Pass : R::Fail, result->failing, result->first_hint);
    }
    if (o.exit_status == 1) {
        // The check refused the file before any report: unreadable, too
        // large, an #include outside the student's folder... the student's to fix.
        g.check = result ? result->report : nlohmann::json(nullptr);
        return verdict(R::Fail, "input", said.empty() ? "the check failed without a message" : said);
    }
    if (o.exit_status == 0) return verdict(R::Error, "check", "the check left no result (whitted's bug; please report it)");
    std::string hint = said.empty() ? "the check " + how_it_ended(o, limit) : said;
    if (o.exit_status == 2) hint = "the check refused its command line (whitted's bug; please report it): " + hint;
    return verdict(R::Error, o.exit_status == 3 ? "environment" : "check", hint);
}

}  // namespace whitted::classroom
