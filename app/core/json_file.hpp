// JSON files (scenes, the stress suite, the exercise manifest, probe files,
// grade manifests, bench.json), parsed strictly and in time linear in their
// size: comments are allowed, anything but whitespace after the value is
// not, and the checks nlohmann's parser does not make are made first. Every
// value is read through a JsonValue, which knows its key path and, for an
// error, finds its line and column, so each reader only states its rules.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "error.hpp"

namespace whitted {

class Inputs;
class JsonValue;

class JsonFile {
public:
    // Parses `text` as if read from `file`, named `display` in messages
    // (file.string() when empty); a malformed file is an InputError.
    JsonFile(std::string text, const std::filesystem::path& file, std::string display = {});
    // A document built in memory: its errors have no position.
    JsonFile(nlohmann::json root, const std::filesystem::path& file, std::string display = {});
    // Inputs::read (input_file.hpp), then parse.
    static JsonFile read(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes, Inputs& inputs,
                         std::string display = {});

    JsonValue root() const;
    const std::filesystem::path& file() const { return file_; }
    const nlohmann::json& json() const { return root_; }
    // Every error of this file ends with this fix unless it names its own.
    void set_fix(std::string fix) { fix_ = std::move(fix); }

    // The error at `key_path` ("" is the whole document); with `at_key`,
    // placed at the key rather than at its value.
    [[noreturn]] void fail(const std::string& key_path, std::string reason, std::string fix = {}, bool at_key = false) const;

private:
    std::filesystem::path file_;
    std::string display_, text_, fix_;
    nlohmann::json root_;
};

// One value of a JsonFile and its key path. The typed reads fail with
// "must be a number, not a string" and the like, naming the path.
class JsonValue {
public:
    JsonValue(const JsonFile& file, const nlohmann::json& value, std::string path)
        : file_(&file), j_(&value), path_(std::move(path)) {}

    const nlohmann::json& json() const { return *j_; }
    const std::string& path() const { return path_; }
    const JsonFile& file() const { return *file_; }
    [[noreturn]] void fail(std::string reason, std::string fix = {}) const { file_->fail(path_, std::move(reason), std::move(fix)); }

    // "a string", "an array", "a number"...: for "must be X, not Y".
    const char* type_name() const;
    // Fails with "must be DESCRIPTION, not TYPE" unless `ok`.
    const JsonValue& expect(bool ok, const std::string& description) const;

    // Objects. `allowed` rejects any other key, suggesting the nearest.
    const JsonValue& object(const std::vector<std::string>& allowed = {}) const;
    bool has(const std::string& key) const { return j_->is_object() && j_->contains(key); }
    std::optional<JsonValue> find(const std::string& key) const;
    JsonValue at(const std::string& key) const;  // "missing required key"
    std::vector<std::pair<std::string, JsonValue>> members() const;
    // Arrays.
    std::vector<JsonValue> items(const std::string& description = "an array") const;

    // Scalars; numbers must be finite.
    double number() const;
    long long integer() const;
    long long integer(long long lo, long long hi, const std::string& unit = {}) const;
    std::string string() const;
    std::string nonempty_string() const;
    // A name that becomes part of file names: letters, digits, '.', '_', '-'.
    std::string file_name_part() const;
    bool boolean() const;

    // Optional members, `fallback` when absent.
    std::string string(const std::string& key, std::string fallback) const;
    std::optional<long long> integer(const std::string& key) const;

private:
    const JsonFile* file_;
    const nlohmann::json* j_;
    std::string path_;
};

// "a.b", "a[3]": key paths in messages, with control characters escaped.
std::string json_key_path(const std::string& base, const std::string& key);
std::string json_index_path(const std::string& base, std::size_t index);

}  // namespace whitted
