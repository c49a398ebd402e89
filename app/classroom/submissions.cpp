#include "submissions.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "gl/shader_source.hpp"

namespace whitted::classroom {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return s;
}

const Exercise* by_number(const std::vector<Exercise>& exercises, int n) {
    for (const auto& e : exercises)
        if (e.number == n) return &e;
    return nullptr;
}

const Exercise* by_name(const std::vector<Exercise>& exercises, const std::string& name) {
    for (const auto& e : exercises)
        if (lower(e.name) == name) return &e;
    return nullptr;
}

std::string numbers(const std::vector<Exercise>& exercises) {
    std::string s;
    for (const auto& e : exercises) s += (s.empty() ? "" : ", ") + std::to_string(e.number);
    return s;
}

bool is_glsl(const fs::path& p) { return lower(p.extension().string()) == ".glsl"; }

bool hidden(const fs::path& p) { return !p.filename().empty() && p.filename().string()[0] == '.'; }

}  // namespace

std::vector<GradeRule> load_grade_rules(const fs::path& file, const std::vector<Exercise>& exercises) {
    const json root = read_json_file(file, "grade manifest", kMaxTextBytes);
    const std::string name = gl::display_path(file);
    const std::string shape = "; the grade manifest is { \"files\": [ { \"glob\": \"*/lab3.glsl\", \"exercise\": 3 } ] }";
    if (!root.is_object()) throw InputError(name + ": must be an object" + shape);
    for (const auto& [k, v] : root.items())
        if (k != "files") throw InputError(name + ": " + k + ": unknown key; the only key is \"files\"" + shape);
    if (!root.contains("files") || !root["files"].is_array()) throw InputError(name + ": files: missing or not an array" + shape);
    std::vector<GradeRule> rules;
    for (std::size_t i = 0; i < root["files"].size(); ++i) {
        const json& r = root["files"][i];
        const std::string at = name + ": files[" + std::to_string(i) + "]";
        if (!r.is_object()) throw InputError(at + ": must be an object { \"glob\": ..., \"exercise\": ... }");
        for (const auto& [k, v] : r.items())
            if (k != "glob" && k != "exercise" && k != "ignore" && k != "student")
                throw InputError(at + "." + k + ": unknown key; a rule has \"glob\" and \"exercise\" (or \"ignore\": true), and may have \"student\"");
        GradeRule rule;
        if (!r.contains("glob") || !r["glob"].is_string() || r["glob"].get<std::string>().empty())
            throw InputError(at + ".glob: missing; give a pattern for paths under the submissions directory, e.g. \"*/lab3.glsl\"");
        rule.glob = r["glob"].get<std::string>();
        if (r.contains("ignore")) {
            if (!r["ignore"].is_boolean()) throw InputError(at + ".ignore: must be true or false");
            rule.ignore = r["ignore"].get<bool>();
        }
        if (r.contains("exercise")) {
            const json& e = r["exercise"];
            if (!e.is_string() && !e.is_number_integer())
                throw InputError(at + ".exercise: must be an exercise number or name (3, \"shadows\", \"03-shadows\")");
            const std::string which = e.is_string() ? e.get<std::string>() : std::to_string(e.get<long long>());
            try {
                rule.exercise = &find_exercise(exercises, which);
            } catch (const Error&) {
                throw InputError(at + ".exercise: no exercise \"" + which + "\" in the course (its numbers: " + numbers(exercises) +
                                 "; whitted check --list names them)");
            }
        }
        if (r.contains("student")) {
            const json& st = r["student"];
            if (!st.is_string() || (st.get<std::string>() != "folder" && st.get<std::string>() != "file"))
                throw InputError(at + ".student: must be \"folder\" (the student is the top folder, the default) or \"file\" (the file's name)");
            rule.student_from_file = st.get<std::string>() == "file";
        }
        if (rule.ignore == (rule.exercise != nullptr))
            throw InputError(at + ": give either \"exercise\" or \"ignore\": true");
        rules.push_back(rule);
    }
    return rules;
}

NameMatch exercise_from_name(const std::string& file_name, const std::vector<Exercise>& exercises) {
    const std::string forms = "; the names recognised are NN-NAME, NN, exN or NAME with .glsl (03-shadows.glsl, 3.glsl, ex3.glsl, shadows.glsl)";
    fs::path p(file_name);
    if (!is_glsl(p)) return {nullptr, "not a .glsl file"};
    const std::string stem = lower(p.stem().string());
    static const std::regex number_re(R"(^(?:ex|exercise)?[-_]?([0-9]{1,2})$)");
    static const std::regex numbered_re(R"(^([0-9]{1,2})[-_](.+)$)");
    std::smatch m;
    if (std::regex_match(stem, m, number_re) && (m[0].str()[0] != '-' && m[0].str()[0] != '_')) {
        const int n = std::stoi(m[1].str());
        if (const Exercise* e = by_number(exercises, n)) return {e, ""};
        return {nullptr, "exercise " + std::to_string(n) + " is not in the course (its numbers: " + numbers(exercises) + ")"};
    }
    if (std::regex_match(stem, m, numbered_re)) {
        const int n = std::stoi(m[1].str());
        const Exercise* named = by_name(exercises, m[2].str());
        const Exercise* numbered = by_number(exercises, n);
        if (named && named == numbered) return {named, ""};
        if (named)
            return {nullptr, "its number " + std::to_string(n) + " and its name " + m[2].str() + " disagree (" + named->name +
                                 " is exercise " + std::to_string(named->number) + "); rename it"};
        return {nullptr, "\"" + m[2].str() + "\" is not the name of an exercise" + forms};
    }
    if (const Exercise* e = by_name(exercises, stem)) return {e, ""};
    return {nullptr, "its name says no exercise" + forms};
}

SubmissionList find_submissions(const fs::path& dir, const std::vector<Exercise>& exercises, const std::vector<GradeRule>& rules,
                                const Exercise* every_file, const std::optional<fs::path>& exclude) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(gl::display_path(dir) + ": " + (fs::exists(dir, ec) ? "is not a directory" : "no such directory") +
                         "; give the directory of the submissions (one folder or .glsl file per student)");
    const auto excluded = [&](const fs::path& p) {
        std::error_code e;
        return exclude && fs::equivalent(p, *exclude, e);
    };
    SubmissionList list;
    // The exercise of one file, by the order the header gives; null with a reason.
    const auto attribute = [&](const std::string& relative, bool top_level, std::string& reason, bool* from_file = nullptr) -> const Exercise* {
        for (std::size_t i = 0; i < rules.size(); ++i)
            if (::fnmatch(rules[i].glob.c_str(), relative.c_str(), 0) == 0) {
                if (rules[i].ignore) reason = "ignored by the grade manifest's files[" + std::to_string(i) + "]";
                if (from_file) *from_file = rules[i].student_from_file;
                return rules[i].exercise;
            }
        if (!is_glsl(relative)) {
            reason = "not a .glsl file";
            return nullptr;
        }
        if (every_file) return every_file;
        if (top_level) {
            reason = "a .glsl file directly in the directory is one student's submission, named after the student; give its exercise with "
                     "--exercise N or a grade.json rule, or put it in a folder named after the student";
            return nullptr;
        }
        const NameMatch m = exercise_from_name(fs::path(relative).filename().string(), exercises);
        reason = m.why_not;
        return m.exercise;
    };

    std::vector<fs::path> entries;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) entries.push_back(it->path());
    if (ec) throw InputError(gl::display_path(dir) + ": cannot read the directory: " + ec.message());
    std::sort(entries.begin(), entries.end());
    for (const fs::path& entry : entries) {
        const std::string top = entry.filename().string();
        if (hidden(entry) || excluded(entry) || (top == "grade.json" && fs::is_regular_file(entry, ec))) continue;
        if (fs::is_directory(fs::symlink_status(entry, ec))) {
            std::vector<fs::path> files;
            fs::recursive_directory_iterator it(entry, ec), end;
            if (ec) throw InputError(gl::display_path(entry) + ": cannot read the directory: " + ec.message());
            for (; it != end; it.increment(ec)) {
                if (ec) break;
                if (hidden(it->path()) || excluded(it->path())) {
                    if (it->is_directory(ec)) it.disable_recursion_pending();
                    continue;
                }
                files.push_back(it->path());
            }
            if (ec) throw InputError(gl::display_path(entry) + ": cannot read the directory: " + ec.message());
            std::sort(files.begin(), files.end());
            std::size_t attributed = 0, ignored = 0, regular = 0;
            for (const fs::path& f : files) {
                const std::string relative = fs::relative(f, dir, ec).generic_string();
                if (fs::is_directory(fs::symlink_status(f, ec))) continue;
                if (!fs::is_regular_file(f, ec)) {
                    list.skipped.push_back({top, relative, fs::is_directory(f, ec) ? "a link to a folder (links to folders are not followed)"
                                                                                    : "not a regular file"});
                    continue;
                }
                std::string reason;
                bool from_file = false;
                ++regular;
                if (const Exercise* e = attribute(relative, false, reason, &from_file)) {
                    list.submissions.push_back({from_file ? f.stem().string() : top, e, f, relative});
                    ++attributed;
                } else {
                    ignored += reason.rfind("ignored by", 0) == 0;
                    list.skipped.push_back({top, relative, reason});
                }
            }
            // A folder the manifest leaves out on purpose is no student either.
            if (attributed == 0 && !(regular > 0 && ignored == regular))
                list.skipped.push_back({top, top + "/", "nothing to check: no file in this folder was attributed to an exercise"});
            // A folder of one exercise whose files are the students is no student.
            const bool own = std::any_of(list.submissions.begin(), list.submissions.end(), [&](const Submission& s) {
                return s.student == top && s.relative.rfind(top + "/", 0) == 0;
            });
            const bool left_out = attributed == 0 && regular > 0 && ignored == regular;
            if (own || (attributed == 0 && !left_out) || std::any_of(list.skipped.begin(), list.skipped.end(), [&](const SkippedFile& k) {
                    return k.student == top && k.relative.rfind(top + "/", 0) == 0 && k.reason.rfind("ignored by", 0) != 0;
                }))
                list.students.push_back(top);
        } else {
            const bool shader = is_glsl(entry);
            std::string reason;
            if (!fs::is_regular_file(entry, ec)) {
                list.skipped.push_back({"", top, "not a regular file or folder"});
            } else if (const Exercise* e = attribute(top, true, reason)) {
                const std::string student = entry.stem().string();
                list.students.push_back(student);
                list.submissions.push_back({student, e, entry, top});
            } else {
                if (shader) list.students.push_back(entry.stem().string());
                list.skipped.push_back({shader ? entry.stem().string() : "", top, reason});
            }
        }
    }

    // Two files of one student for one exercise: which to grade is the
    // teacher's choice, not a guess.
    std::map<std::pair<std::string, int>, std::vector<std::size_t>> by_pair;
    for (std::size_t i = 0; i < list.submissions.size(); ++i)
        by_pair[{list.submissions[i].student, list.submissions[i].exercise->number}].push_back(i);
    std::set<std::size_t> dropped;
    for (const auto& [key, idx] : by_pair) {
        if (idx.size() < 2) continue;
        std::string names;
        for (std::size_t i : idx) names += (names.empty() ? "" : ", ") + list.submissions[i].relative;
        for (std::size_t i : idx) {
            list.skipped.push_back({key.first, list.submissions[i].relative,
                                    "more than one file of " + key.first + " for exercise " + std::to_string(key.second) + " (" + names +
                                        "); keep one, or attribute them with grade.json rules"});
            dropped.insert(i);
        }
    }
    std::vector<Submission> kept;
    for (std::size_t i = 0; i < list.submissions.size(); ++i)
        if (!dropped.count(i)) kept.push_back(list.submissions[i]);
    std::sort(kept.begin(), kept.end(), [](const Submission& a, const Submission& b) {
        return std::tie(a.student, a.exercise->number, a.relative) < std::tie(b.student, b.exercise->number, b.relative);
    });
    list.submissions = std::move(kept);
    for (const auto& sub : list.submissions) list.students.push_back(sub.student);
    std::sort(list.skipped.begin(), list.skipped.end(),
              [](const SkippedFile& a, const SkippedFile& b) { return a.relative < b.relative; });
    std::sort(list.students.begin(), list.students.end());
    list.students.erase(std::unique(list.students.begin(), list.students.end()), list.students.end());
    return list;
}

}  // namespace whitted::classroom
