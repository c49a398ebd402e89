#include "class_roster.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/output_file.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"

namespace whitted::serve {
namespace {

constexpr std::size_t kTokenHex = 32;
constexpr std::uintmax_t kMaxRosterBytes = 4u << 20;
constexpr std::size_t kMaxStudents = 20000;

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    return s.substr(i);
}

bool valid_token(std::string_view t) {
    if (t.size() != kTokenHex) return false;
    for (char c : t)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    return true;
}

// Whether `id` may be a student's id (and so a folder under DIR).
bool valid_student_id(std::string_view id) {
    if (id.empty() || id.size() > 64 || id[0] == '.' || id[0] == '-') return false;
    for (char c : id)
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-'))
            return false;
    return true;
}

// Byte strings equal, in time that depends only on their lengths.
bool equal_in_constant_time(std::string_view a, std::string_view b) {
    // The length of a token is no secret (it is always 32); its bytes are.
    if (a.size() != b.size()) return false;
    volatile unsigned char diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) diff = static_cast<unsigned char>(diff | (a[i] ^ b[i]));
    return diff == 0;
}

// An error on line n of the file.
InputError at(const std::filesystem::path& file, int n, std::string reason, std::string fix = {}) {
    return InputError({.subject = display_path(file), .line = static_cast<std::size_t>(n), .reason = std::move(reason), .fix = std::move(fix)});
}

}  // namespace

std::string new_token() {
    unsigned char bytes[kTokenHex / 2];
    std::size_t got = 0;
    while (got < sizeof bytes) {
        const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw EnvironmentError({.reason = std::string("cannot make a token: getrandom: ") + std::strerror(errno)});
        got += static_cast<std::size_t>(n);
    }
    static const char* hex = "0123456789abcdef";
    std::string t;
    for (unsigned char b : bytes) {
        t += hex[b >> 4];
        t += hex[b & 15];
    }
    return t;
}

std::optional<int> Roster::who(std::string_view token) const {
    // Every comparison is made, so the time says nothing of which matched.
    int found = -2;
    if (!valid_token(token)) return std::nullopt;
    for (std::size_t i = 0; i < students.size(); ++i)
        if (equal_in_constant_time(students[i].token, token)) found = static_cast<int>(i);
    if (equal_in_constant_time(teacher_token, token)) found = kTeacher;
    if (found == -2) return std::nullopt;
    return found;
}

Roster read_tokens(const std::filesystem::path& file, Inputs& inputs) {
    const std::string text = inputs.read(file, "tokens file", kMaxRosterBytes);
    Roster r;
    std::istringstream in(text);
    std::string line;
    std::set<std::string> seen;
    for (int n = 1; std::getline(in, line); ++n) {
        line = trim(line);
        if (line.empty() || line[0] == '#') continue;
        const auto comma = line.find(',');
        if (comma == std::string::npos) throw at(file, n, "expected id,token (the file `whitted serve --roster` writes)");
        const std::string id = trim(line.substr(0, comma)), token = trim(line.substr(comma + 1));
        if (!valid_token(token)) throw at(file, n, "the token is not 32 hex digits", "delete the line and run whitted serve --roster again to make one");
        if (id == "(teacher)") {
            r.teacher_token = token;
            continue;
        }
        if (!valid_student_id(id))
            throw at(file, n, "\"" + printable(id) + "\" is not a student id (letters, digits, '.', '_', '-', at most 64)");
        if (!seen.insert(id).second) throw at(file, n, "the id " + id + " comes twice");
        if (r.students.size() >= kMaxStudents) throw at(file, n, "more than " + std::to_string(kMaxStudents) + " students");
        r.students.push_back({id, token});
    }
    if (r.teacher_token.empty())
        throw InputError({.subject = display_path(file), .reason = "no (teacher),TOKEN line", .fix = "run whitted serve --roster to make one"});
    return r;
}

std::vector<std::string> read_roster(const std::filesystem::path& file, Inputs& inputs) {
    const std::string text = inputs.read(file, "roster", kMaxRosterBytes);
    std::vector<std::string> ids;
    std::set<std::string> seen;
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        line = trim(line);
        if (n == 1 && line.size() >= 3 && static_cast<unsigned char>(line[0]) == 0xEF) line = line.substr(3);  // a BOM
        if (line.empty() || line[0] == '#') continue;
        std::string id = trim(line.substr(0, line.find(',')));
        if (id.size() >= 2 && id.front() == '"' && id.back() == '"') id = id.substr(1, id.size() - 2);
        if (ids.empty() && (id == "id" || id == "student")) continue;
        if (!valid_student_id(id))
            throw at(file, n, "\"" + printable(id) + "\" is not a student id: use letters, digits, '.', '_' and '-' (at most 64, "
                     "not starting with '.' or '-'); it names the student's folder");
        if (!seen.insert(id).second) throw at(file, n, "the id " + id + " comes twice", "each student once");
        if (ids.size() >= kMaxStudents) throw at(file, n, "more than " + std::to_string(kMaxStudents) + " students");
        ids.push_back(id);
    }
    if (ids.empty()) throw InputError({.subject = display_path(file), .reason = "no student id in it (one a line)"});
    return ids;
}

int merge_roster(Roster& r, const std::vector<std::string>& ids) {
    int added = 0;
    for (const auto& id : ids) {
        bool have = false;
        for (const auto& s : r.students) have = have || s.id == id;
        if (have) continue;
        r.students.push_back({id, new_token()});
        ++added;
    }
    if (r.teacher_token.empty()) r.teacher_token = new_token();
    return added;
}

void write_tokens(const std::filesystem::path& file, const Roster& r) {
    std::string text = "# whitted serve: each student's token (give each student theirs alone); keep this file private\n";
    text += "(teacher)," + r.teacher_token + "\n";
    for (const auto& s : r.students) text += s.id + "," + s.token + "\n";
    const std::string tmp = file.string() + ".tmp-XXXXXX";
    std::string name = tmp;
    const int fd = ::mkstemp(name.data());  // O_EXCL, mode 0600
    if (fd < 0) throw EnvironmentError({.reason = "cannot write " + display_path(file) + ": " + std::strerror(errno)});
    if (const int e = write_all(fd, text)) {
        ::close(fd);
        ::unlink(name.c_str());
        throw EnvironmentError({.reason = "cannot write " + display_path(file) + ": " + std::strerror(e)});
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0 || ::rename(name.c_str(), file.c_str()) != 0) {
        const int e = errno;
        ::unlink(name.c_str());
        throw EnvironmentError({.reason = "cannot write " + display_path(file) + ": " + std::strerror(e)});
    }
}

}  // namespace whitted::serve
