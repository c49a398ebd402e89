#include "json_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <set>

#include "edit_distance.hpp"
#include "input_file.hpp"
#include "paths.hpp"
#include "printable.hpp"
#include "scene.hpp"

namespace whitted {

using json = nlohmann::json;

std::string json_key_path(const std::string& base, const std::string& key) {
    return base.empty() ? printable(key) : base + "." + printable(key);
}

std::string json_index_path(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

namespace {

// The text as nlohmann reads it, reporting how far it has read to `at`: a
// SAX event then knows where its token ends.
struct TrackedIterator {
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    const char* p;
    const char** at;
    reference operator*() const { return *p; }
    TrackedIterator& operator++() {
        *at = ++p;
        return *this;
    }
    bool operator==(const TrackedIterator& o) const { return p == o.p; }
};

// One linear SAX pass over the text. Check mode makes the checks nlohmann's
// DOM parser cannot: duplicate keys (the last would silently win), nesting
// deeper than a file can use (the DOM's memory and time grow with it),
// numbers that overflow or underflow a double (nlohmann turns 1e-400 into 0
// without a word). Find mode, run only for a message, finds where the value
// (or key) at a key path starts.
class Scan : public nlohmann::json_sax<json> {
public:
    static constexpr std::size_t kMaxDepth = 32;  // a scene needs 4

    Scan(std::string_view text, const std::string& display, const std::string* target = nullptr, bool at_key = false)
        : text_(text), display_(display), target_(target), at_key_(at_key), at_(text.data()) {}

    void run() {
        json::sax_parse(TrackedIterator{text_.data(), &at_}, TrackedIterator{text_.data() + text_.size(), &at_}, this,
                        nlohmann::detail::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
    }
    std::optional<std::size_t> found;

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(true); }
    bool number_unsigned(number_unsigned_t) override { return value(true); }
    bool number_float(number_float_t v, const string_t& text) override {
        if (!value(true)) return false;
        // A literal with a non-zero digit before its exponent that came out as
        // zero has underflowed.
        const auto mantissa_end = std::find_if(text.begin(), text.end(), [](char c) { return c == 'e' || c == 'E'; });
        if (v == 0.0 && std::any_of(text.begin(), mantissa_end, [](char c) { return c >= '1' && c <= '9'; }))
            fail("is too small to represent (" + printable(text) + " underflows to 0)", "write 0 if 0 is meant");
        return true;
    }
    bool string(string_t& s) override {
        if (!value()) return false;
        // "\u0000" would cut a file name short, here and in every message.
        if (s.find('\0') != string_t::npos) fail("holds a NUL character (\\u0000)", "remove it");
        return true;
    }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t& k) override {
        Frame& f = stack_.back();
        f.key = k;
        start_ = token_start();
        end_ = static_cast<std::size_t>(at_ - text_.data());
        if (target_ && path() == *target_ && at_key_) return stop();
        if (!f.keys.insert(k).second) fail("duplicate key (each key may appear once)");
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
        if (e.id == 406) {
            // A literal beyond the range of a double (1e999) is JSON's only way
            // to spell infinity; the value it was meant for is the next one.
            if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
            start_ = token_start();
            fail("must be finite (NaN and infinity are not allowed; this number overflows a double)");
        }
        // nlohmann's message reads "[json.exception.parse_error.101] parse error at line L, column C: why".
        const std::string msg = e.what();
        ErrorDetail d{.subject = display_};
        const auto at = msg.find("at line "), tag = msg.find("] ");
        int used = 0;
        if (at != std::string::npos) std::sscanf(msg.c_str() + at, "at line %zu, column %zu: %n", &d.line, &d.column, &used);
        if (used == 0) d.line = d.column = 0;
        d.reason = "malformed JSON: " + printable(used > 0 ? msg.substr(at + static_cast<std::size_t>(used)) : msg.substr(tag == std::string::npos ? 0 : tag + 2));
        throw InputError(d);
    }

    // Line and column (from 1) of byte `offset`.
    void locate(std::size_t offset, ErrorDetail& d) const {
        const std::string_view before = text_.substr(0, offset);
        d.line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
        const auto nl = before.rfind('\n');
        d.column = offset - (nl == std::string_view::npos ? 0 : nl + 1) + 1;
    }

private:
    struct Frame {
        bool array;
        long index = -1;
        std::string key;
        std::set<std::string> keys;
    };

    [[noreturn]] void fail(const std::string& why, const std::string& fix = {}) const {
        ErrorDetail d{.subject = display_, .key = path().empty() ? "(top level)" : path(), .reason = why, .fix = fix};
        locate(start_, d);
        throw InputError(d);
    }
    // The key path of the value being read; built only for a message or a search.
    std::string path() const {
        std::string p;
        for (const Frame& f : stack_) {
            if (f.array) p = json_index_path(p, static_cast<std::size_t>(std::max(0L, f.index)));
            else p = json_key_path(p, f.key);
        }
        return p;
    }
    // Between two SAX events lie only blanks, comments, ',' and ':'; the
    // token of this event starts after them.
    std::size_t token_start() const {
        std::size_t o = end_;
        if (o == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF") o = 3;
        while (o < text_.size()) {
            const char c = text_[o];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == ':') {
                ++o;
            } else if (c == '/' && text_.substr(o, 2) == "//") {
                o = std::min(text_.size(), text_.find('\n', o));
            } else if (c == '/' && text_.substr(o, 2) == "/*") {
                const auto close = text_.find("*/", o + 2);
                o = close == std::string_view::npos ? text_.size() : close + 2;
            } else {
                break;
            }
        }
        return o;
    }
    bool stop() {
        found = start_;
        return false;
    }
    // `number`: the lexer has read one character past a number to see it end.
    bool value(bool number = false) {
        if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
        start_ = token_start();
        end_ = static_cast<std::size_t>(at_ - text_.data());
        if (number && end_ > start_ && std::string_view("0123456789.eE+-").find(text_[end_ - 1]) == std::string_view::npos) --end_;
        if (target_ && path() == *target_) return stop();
        return true;
    }
    bool open(bool array) {
        if (!value()) return false;
        if (stack_.size() >= kMaxDepth)
            fail("nested deeper than " + std::to_string(kMaxDepth) + " levels (whitted's files need at most 6; is it the right file?)");
        stack_.push_back({array, -1, {}, {}});
        return true;
    }
    bool close() {
        stack_.pop_back();
        end_ = static_cast<std::size_t>(at_ - text_.data());
        return true;
    }

    std::string_view text_;
    const std::string& display_;
    const std::string* target_;
    bool at_key_;
    const char* at_;
    std::size_t start_ = 0, end_ = 0;
    std::vector<Frame> stack_;
};

}  // namespace

JsonFile::JsonFile(std::string text, const std::filesystem::path& file, std::string display)
    : file_(file), display_(display.empty() ? display_path(file) : std::move(display)), text_(std::move(text)) {
    // nlohmann's lexer takes a NUL byte for the end of the input, so what
    // follows one would be ignored; a JSON file is text.
    if (const auto nul = text_.find('\0'); nul != std::string::npos) {
        ErrorDetail d{.subject = display_, .reason = "holds a NUL byte (offset " + std::to_string(nul) + ")",
                      .fix = "JSON is UTF-8 text (is it the right file?)"};
        Scan(text_, display_).locate(nul, d);
        throw InputError(d);
    }
    Scan(text_, display_).run();
    // Only well-formed, shallow text gets here, so the DOM parse cannot fail.
    root_ = json::parse(text_.begin(), text_.end(), nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
}

JsonFile::JsonFile(nlohmann::json root, const std::filesystem::path& file, std::string display)
    : file_(file), display_(display.empty() ? display_path(file) : std::move(display)), root_(std::move(root)) {}

JsonFile JsonFile::read(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes, Inputs& inputs,
                        std::string display) {
    return JsonFile(inputs.read(file, what, max_bytes), file, std::move(display));
}

JsonValue JsonFile::root() const { return JsonValue(*this, root_, ""); }

void JsonFile::fail(const std::string& key_path, std::string reason, std::string fix, bool at_key) const {
    ErrorDetail d{.subject = display_, .key = key_path.empty() ? "(top level)" : key_path, .reason = std::move(reason),
                  .fix = fix.empty() ? fix_ : std::move(fix)};
    // The position is looked for only now: a second pass, for one message.
    // A key that is missing is placed at the object that lacks it.
    for (std::string at = key_path; !text_.empty(); at = at.substr(0, at.find_last_of(".[") == std::string::npos ? 0 : at.find_last_of(".["))) {
        Scan find(text_, display_, &at, at_key);
        find.run();
        if (find.found || at.empty()) {
            find.locate(find.found.value_or(0), d);
            break;
        }
    }
    throw InputError(d);
}

const char* JsonValue::type_name() const {
    switch (j_->type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::string: return "a string";
        case json::value_t::array: return "an array";
        case json::value_t::object: return "an object";
        default: return "a number";
    }
}

const JsonValue& JsonValue::expect(bool ok, const std::string& description) const {
    if (!ok) fail("must be " + description + ", not " + type_name());
    return *this;
}

const JsonValue& JsonValue::object(const std::vector<std::string>& allowed) const {
    expect(j_->is_object(), "an object");
    if (allowed.empty()) return *this;
    for (const auto& [key, value] : j_->items()) {
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        std::string best, list;
        std::size_t best_d = 3;  // only suggest close matches
        for (const auto& a : allowed) {
            if (const std::size_t d = edit_distance(key, a); d < best_d) best_d = d, best = a;
            list += (list.empty() ? "" : ", ") + a;
        }
        file_->fail(json_key_path(path_, key), "unknown key" + (best.empty() ? "" : " (did you mean \"" + best + "\"?)"),
                    "allowed here: " + list, /*at_key=*/true);
    }
    return *this;
}

std::optional<JsonValue> JsonValue::find(const std::string& key) const {
    object();
    const auto it = j_->find(key);
    if (it == j_->end()) return std::nullopt;
    return JsonValue(*file_, *it, json_key_path(path_, key));
}

JsonValue JsonValue::at(const std::string& key) const {
    if (auto v = find(key)) return *v;
    file_->fail(json_key_path(path_, key), "missing required key");
}

std::vector<std::pair<std::string, JsonValue>> JsonValue::members() const {
    object();
    std::vector<std::pair<std::string, JsonValue>> out;
    for (const auto& [key, value] : j_->items()) out.emplace_back(key, JsonValue(*file_, value, json_key_path(path_, key)));
    return out;
}

std::vector<JsonValue> JsonValue::items(const std::string& description) const {
    expect(j_->is_array(), description);
    std::vector<JsonValue> out;
    for (std::size_t i = 0; i < j_->size(); ++i) out.emplace_back(*file_, (*j_)[i], json_index_path(path_, i));
    return out;
}

double JsonValue::number() const {
    expect(j_->is_number(), "a number");
    const double v = j_->get<double>();
    if (!std::isfinite(v)) fail("must be finite (NaN and infinity are not allowed)");
    return v;
}

long long JsonValue::integer() const {
    if (!j_->is_number_integer()) fail(std::string("must be an integer, not ") + (j_->is_number() ? "a fraction" : type_name()));
    if (j_->is_number_unsigned() && j_->get<unsigned long long>() > static_cast<unsigned long long>(1LL << 62)) fail("is out of range");
    return j_->get<long long>();
}

long long JsonValue::integer(long long lo, long long hi, const std::string& unit) const {
    const long long v = integer();
    if (v < lo || v > hi) fail("must be " + Range<long long>{lo, hi}.between() + (unit.empty() ? "" : " " + unit));
    return v;
}

std::string JsonValue::string() const {
    expect(j_->is_string(), "a string");
    return j_->get<std::string>();
}

std::string JsonValue::nonempty_string() const {
    std::string s = string();
    if (s.empty()) fail("must be a non-empty string");
    return s;
}

std::string JsonValue::file_name_part() const {
    std::string s = string();
    if (s.empty() || s[0] == '.' || s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") != std::string::npos)
        fail("must be letters, digits, '.', '_' or '-', not starting with '.' (it names image files)");
    return s;
}

bool JsonValue::boolean() const {
    if (!j_->is_boolean()) fail("must be true or false");
    return j_->get<bool>();
}

std::string JsonValue::string(const std::string& key, std::string fallback) const {
    const auto v = find(key);
    return v ? v->string() : std::move(fallback);
}

std::optional<long long> JsonValue::integer(const std::string& key) const {
    const auto v = find(key);
    return v ? std::optional<long long>(v->integer()) : std::nullopt;
}

}  // namespace whitted
