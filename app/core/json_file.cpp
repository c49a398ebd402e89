#include "json_file.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "error.hpp"
#include "input_file.hpp"
#include "printable.hpp"

namespace whitted {

using json = nlohmann::json;

std::string json_key_path(const std::string& base, const std::string& key) {
    return base.empty() ? printable(key) : base + "." + printable(key);
}

std::string json_index_path(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

namespace {

// The checks nlohmann's DOM parser cannot make, in one linear SAX pass over
// the text before the DOM is built: duplicate keys (the last would silently
// win), nesting deeper than a scene can use (the DOM's memory and time grow
// with it), numbers that overflow or underflow a double (nlohmann turns
// 1e-400 into 0 without a word), each named by its key path.
class JsonChecks : public nlohmann::json_sax<json> {
public:
    static constexpr std::size_t kMaxDepth = 32;  // a scene needs 4

    explicit JsonChecks(const std::filesystem::path& file) : file_(file) {}

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t v, const string_t& text) override {
        value();
        // A literal with a non-zero digit before its exponent that came out as
        // zero has underflowed.
        if (v == 0.0) {
            for (char c : text) {
                if (c == 'e' || c == 'E') break;
                if (c >= '1' && c <= '9')
                    fail(path(), "is too small to represent (" + printable(text) + " underflows to 0); write 0 if 0 is meant");
            }
        }
        return true;
    }
    bool string(string_t& s) override {
        value();
        // "\u0000" would cut a file name short, here and in every message.
        if (s.find('\0') != string_t::npos) fail(path(), "holds a NUL character (\\u0000); remove it");
        return true;
    }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t& k) override {
        Frame& f = stack_.back();
        f.key = k;
        if (!f.keys.insert(k).second) fail(path(), "duplicate key (each key may appear once)");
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
            fail(path(), "must be finite (NaN and infinity are not allowed; this number overflows a double)");
        }
        // nlohmann's message reads "[json.exception.parse_error.101] parse error at line L, column C: ...".
        std::string msg = e.what();
        const auto at = msg.find("at line ");
        msg = at == std::string::npos ? msg : msg.substr(at + 3);
        throw InputError(file_.string() + ": malformed JSON " + printable(msg));
    }

private:
    struct Frame {
        bool array;
        long index = -1;
        std::string key;
        std::set<std::string> keys;
    };

    [[noreturn]] void fail(const std::string& where, const std::string& why) const {
        throw InputError(file_.string() + ": " + (where.empty() ? "(top level)" : where) + ": " + why);
    }
    // The key path of the value being read; built only for a message.
    std::string path() const {
        std::string p;
        for (const Frame& f : stack_) {
            if (f.array) p = json_index_path(p, static_cast<std::size_t>(std::max(0L, f.index)));
            else p = json_key_path(p, f.key);
        }
        return p;
    }
    bool value() {
        if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
        return true;
    }
    bool open(bool array) {
        value();
        if (stack_.size() >= kMaxDepth)
            fail(path(), "nested deeper than " + std::to_string(kMaxDepth) + " levels (whitted's files need at most 6; is it the right file?)");
        stack_.push_back({array, -1, {}, {}});
        return true;
    }
    bool close() {
        stack_.pop_back();
        return true;
    }

    const std::filesystem::path& file_;
    std::vector<Frame> stack_;
};

}  // namespace

json parse_json_text(std::string_view text, const std::filesystem::path& file) {
    // nlohmann's lexer takes a NUL byte for the end of the input, so what
    // follows one would be ignored; a scene file is text.
    if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
        throw InputError(file.string() + ": line " + std::to_string(line) + ": holds a NUL byte (offset " + std::to_string(nul) +
                         "); JSON is UTF-8 text (is it the right file?)");
    }
    JsonChecks checks(file);
    json::sax_parse(text.begin(), text.end(), &checks, nlohmann::detail::input_format_t::json, /*strict=*/true,
                    /*ignore_comments=*/true);
    // Only well-formed, shallow text gets here, so the DOM parse cannot fail.
    return json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
}

json read_json_file(const std::filesystem::path& file, std::string_view what, std::uintmax_t max_bytes) {
    return parse_json_text(read_input_file(file, what, max_bytes), file);
}

}  // namespace whitted
