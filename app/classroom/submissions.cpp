#include "submissions.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <fnmatch.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <regex>
#include <set>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"

namespace whitted::classroom {

namespace fs = std::filesystem;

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

// How deep a student's folder may go, and how many entries a class may have:
// past them one row says what was not read (a tree 1,500 folders deep, or a
// million files, is a prank, not a submission).
constexpr int kMaxDepth = 16;
constexpr std::size_t kMaxEntries = 100000;
// A check opens its file by path; PATH_MAX is 4096 with the NUL.
constexpr std::size_t kMaxPathBytes = 4000;

struct Found {
    std::string relative;  // under DIR, '/'-separated
    bool regular = false;  // a regular file to attribute; else `reason` says why not
    std::string reason;
};

std::string error_text(int err) { return std::strerror(err); }

// The kind of a non-regular entry, in words.
std::string not_read(const struct stat& st) {
    if (S_ISLNK(st.st_mode))
        return "a symbolic link; grade follows no links (one can name another student's file or a file outside the class): "
               "hand in the file itself";
    if (S_ISFIFO(st.st_mode)) return "a named pipe, not a file";
    if (S_ISSOCK(st.st_mode)) return "a socket, not a file";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device, not a file";
    return "not a regular file";
}

struct Entry {
    std::string name;
    struct stat st {};
    int err = 0;  // when fstatat failed
};

// The entries of the open folder `fd` (taken over and closed), sorted by
// their bytes; `err` is set when the folder cannot be read (or not whole).
std::vector<Entry> entries_of(int fd, int& err) {
    err = 0;
    std::vector<Entry> list;
    DIR* d = ::fdopendir(fd);
    if (!d) {
        err = errno;
        ::close(fd);
        return list;
    }
    errno = 0;
    while (const dirent* e = ::readdir(d)) {
        const std::string name = e->d_name;
        if (name != "." && name != "..") {
            Entry entry;
            entry.name = name;
            if (::fstatat(::dirfd(d), name.c_str(), &entry.st, AT_SYMLINK_NOFOLLOW) != 0) entry.err = errno;
            list.push_back(std::move(entry));
        }
        errno = 0;
    }
    err = errno;
    ::closedir(d);
    std::sort(list.begin(), list.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; });
    return list;
}

// The row of an entry that is neither a folder nor a regular file, or a
// hidden one; empty when it is to be read.
std::string reason_not_read(const Entry& e) {
    if (e.err != 0) return "cannot read: " + error_text(e.err);
    if (e.name[0] == '.')
        return S_ISDIR(e.st.st_mode) ? "a hidden folder (its name starts with a dot); not read"
                                      : "a hidden file (its name starts with a dot); not read";
    if (S_ISDIR(e.st.st_mode) || S_ISREG(e.st.st_mode)) return {};
    return not_read(e.st);
}

// Everything under the folder `name` of the open folder `parent` (its path
// under DIR is `prefix`, ending in '/'), never following a link: regular
// files to attribute, and a row with the reason for everything else.
void walk(int parent, const std::string& name, const std::string& prefix, int depth, std::vector<Found>& out, std::size_t& entries) {
    const int fd = ::openat(parent, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        out.push_back({prefix, false, "cannot read the folder: " + error_text(errno)});
        return;
    }
    // Kept open for the sub-folders' openat: entries_of closes its own copy.
    const int self = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
    int err = 0;
    const std::vector<Entry> list = entries_of(fd, err);
    if (err != 0) out.push_back({prefix, false, "cannot read the folder: " + error_text(err)});
    for (const Entry& e : list) {
        const std::string relative = prefix + e.name;
        if (++entries > kMaxEntries) {
            if (entries == kMaxEntries + 1)
                out.push_back({relative, false, "more than " + std::to_string(kMaxEntries) +
                                                    " entries under the submissions folder; this one and the rest were not read"});
            continue;
        }
        const bool folder = e.err == 0 && S_ISDIR(e.st.st_mode);
        if (const std::string why = reason_not_read(e); !why.empty()) {
            out.push_back({relative + (folder ? "/" : ""), false, why});
        } else if (folder) {
            if (depth >= kMaxDepth || self < 0)
                out.push_back({relative + "/", false, self < 0 ? "cannot read the folder: " + error_text(errno)
                                                               : "a folder more than " + std::to_string(kMaxDepth) + " levels deep; not read"});
            else
                walk(self, e.name, relative + "/", depth + 1, out, entries);
        } else {
            out.push_back({relative, true, ""});
        }
    }
    if (self >= 0) ::close(self);
}

}  // namespace

std::vector<GradeRule> load_grade_rules(const fs::path& file, const std::vector<Exercise>& exercises, Inputs& inputs) {
    const JsonFile doc = JsonFile::read(file, "grade manifest", kMaxTextBytes, inputs, display_path(file));
    const nlohmann::json& root = doc.json();
    if (!root.is_object() || !root.contains("files") || !root["files"].is_array())
        doc.fail(root.is_object() ? "files" : "", root.is_object() ? "missing or not an array" : "must be an object",
                 "the grade manifest is { \"files\": [ { \"glob\": \"*/lab3.glsl\", \"exercise\": 3 } ] }");
    std::vector<GradeRule> rules;
    for (const JsonValue& r : doc.root().object({"files"}).at("files").items()) {
        if (!r.json().is_object()) r.fail("must be an object { \"glob\": ..., \"exercise\": ... }");
        r.object({"glob", "exercise", "ignore", "student"});
        GradeRule rule;
        const auto glob = r.find("glob");
        if (!glob || !glob->json().is_string() || glob->string().empty())
            doc.fail(json_key_path(r.path(), "glob"), "missing", "give a pattern for paths under the submissions directory, e.g. \"*/lab3.glsl\"");
        rule.glob = glob->string();
        if (auto v = r.find("ignore")) rule.ignore = v->boolean();
        if (auto e = r.find("exercise")) {
            if (!e->json().is_string() && !e->json().is_number_integer()) e->fail("must be an exercise number or name (3, \"shadows\", \"03-shadows\")");
            const std::string which = e->json().is_string() ? e->string() : std::to_string(e->integer());
            try {
                rule.exercise = &find_exercise(exercises, which);
            } catch (const Error&) {
                e->fail("no exercise \"" + printable(which) + "\" in the course (its numbers: " + numbers(exercises) + ")",
                        "whitted check --list names them");
            }
        }
        if (auto st = r.find("student")) {
            if (!st->json().is_string() || (st->string() != "folder" && st->string() != "file"))
                st->fail("must be \"folder\" (the student is the top folder, the default) or \"file\" (the file's name)");
            rule.student_from_file = st->string() == "file";
        }
        if (rule.ignore == (rule.exercise != nullptr)) r.fail("give either \"exercise\" or \"ignore\": true");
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
                                const Exercise* every_file, const std::optional<fs::path>& manifest) {
    const int root = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (root < 0) {
        const int err = errno;
        throw InputError({.subject = display_path(dir),
                          .reason = err == ENOENT ? "no such directory" : err == ENOTDIR ? "is not a directory" : "cannot read it: " + error_text(err),
                          .fix = "give the directory of the submissions (one folder or .glsl file per student)"});
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{root};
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
    const auto too_long = [&](const std::string& relative) {
        return (fs::absolute(dir) / relative).native().size() > kMaxPathBytes;
    };

    // The top level: each folder is a student, each file a student or a row.
    const int root_copy = ::fcntl(root, F_DUPFD_CLOEXEC, 0);
    int top_err = 0;
    const std::vector<Entry> top_entries = root_copy >= 0 ? entries_of(root_copy, top_err) : std::vector<Entry>{};
    if (root_copy < 0 || top_err != 0) {
        const int err = root_copy < 0 ? errno : top_err;
        throw InputError({.subject = display_path(dir), .reason = "cannot read the directory: " + error_text(err)});
    }
    std::size_t entries = top_entries.size();
    for (const Entry& top_entry : top_entries) {
        const std::string& top = top_entry.name;
        const bool is_folder = top_entry.err == 0 && S_ISDIR(top_entry.st.st_mode);
        if (const std::string why = reason_not_read(top_entry); !why.empty()) {
            list.skipped.push_back({"", top + (is_folder ? "/" : ""), why});
            continue;
        }
        if (!is_folder) {
            const fs::path entry = dir / top;
            if (manifest && top == "grade.json") {
                std::error_code ec;
                if (fs::equivalent(entry, *manifest, ec)) {
                    list.skipped.push_back({"", top, "the grade manifest of this run (read, not graded)"});
                    continue;
                }
            }
            const bool shader = is_glsl(top);
            std::string reason;
            if (too_long(top)) {
                list.skipped.push_back({shader ? fs::path(top).stem().string() : "", top, "its path is longer than 4000 bytes; not read"});
            } else if (const Exercise* e = attribute(top, true, reason)) {
                const std::string student = fs::path(top).stem().string();
                list.students.push_back(student);
                list.submissions.push_back({student, e, entry, top, entry});
            } else {
                if (shader) list.students.push_back(fs::path(top).stem().string());
                list.skipped.push_back({shader ? fs::path(top).stem().string() : "", top, reason});
            }
            continue;
        }
        std::vector<Found> found;
        walk(root, top, top + "/", 1, found, entries);
        std::size_t attributed = 0, ignored = 0, regular = 0;
        for (const Found& f : found) {
            if (!f.regular) {
                list.skipped.push_back({top, f.relative, f.reason});
                continue;
            }
            if (too_long(f.relative)) {
                list.skipped.push_back({top, f.relative, "its path is longer than 4000 bytes; not read"});
                continue;
            }
            std::string reason;
            bool from_file = false;
            ++regular;
            const fs::path file = dir / f.relative;
            if (const Exercise* e = attribute(f.relative, false, reason, &from_file)) {
                // The folder an #include may reach: the student's own; a
                // student named by the file owns nothing but the file.
                list.submissions.push_back({from_file ? file.stem().string() : top, e, file, f.relative, from_file ? file : dir / top});
                ++attributed;
            } else {
                ignored += reason.rfind("ignored by", 0) == 0;
                list.skipped.push_back({top, f.relative, reason});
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
        for (std::size_t i : idx) names += (names.empty() ? "" : ", ") + escaped_name(list.submissions[i].relative);
        for (std::size_t i : idx) {
            list.skipped.push_back({key.first, list.submissions[i].relative,
                                    "more than one file of " + escaped_name(key.first) + " for exercise " + std::to_string(key.second) + " (" + names +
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
