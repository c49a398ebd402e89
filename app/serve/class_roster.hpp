// The class of `whitted serve --class DIR`: the students' ids and their
// tokens, and the teacher's token. The tokens file (DIR-tokens.csv beside
// DIR, mode 0600) holds `id,token` lines and one `(teacher),token` line;
// `--roster FILE` (one id a line, or a CSV whose first column is the id)
// adds the students that have no token yet and writes the file again.
// Tokens are 128 random bits in hex, compared in constant time.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_file.hpp"

namespace whitted::serve {

struct Student {
    std::string id;     // letters, digits, '.', '_', '-'; 1..64 bytes, not starting with '.'
    std::string token;  // 32 hex digits
};

struct Roster {
    std::vector<Student> students;  // in the tokens file's order
    std::string teacher_token;

    // Who holds `token`: a student's index, kTeacher, or nothing. Every
    // token is compared, each in constant time, whatever matches.
    static constexpr int kTeacher = -1;
    std::optional<int> who(std::string_view token) const;
};

// 32 hex digits from getrandom(2). Throws EnvironmentError.
std::string new_token();

// Reads the tokens file (InputError naming the line when malformed).
Roster read_tokens(const std::filesystem::path& file, Inputs& inputs);

// Reads a roster: ids, one a line (a CSV's first column; a header line
// "id" or "student" and blank or '#' lines are skipped). InputError names
// the line of an invalid or repeated id.
std::vector<std::string> read_roster(const std::filesystem::path& file, Inputs& inputs);

// The tokens file for `roster` plus `existing`: existing tokens kept, new
// ones made; the teacher's made when missing. Returns how many were new.
int merge_roster(Roster& existing, const std::vector<std::string>& ids);

// Writes the tokens file atomically with mode 0600.
void write_tokens(const std::filesystem::path& file, const Roster& roster);

}  // namespace whitted::serve
