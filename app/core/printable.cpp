#include "printable.hpp"

#include <cstdio>

namespace whitted {

namespace {

// The length of the valid UTF-8 sequence at text[i] (1 to 4), or 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = b(i);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xbf;
    if (c < 0x80) return 1;
    if (c >= 0xc2 && c <= 0xdf) n = 2;
    else if (c >= 0xe0 && c <= 0xef) {
        n = 3;
        if (c == 0xe0) lo = 0xa0;
        if (c == 0xed) hi = 0x9f;  // no surrogates
    } else if (c >= 0xf0 && c <= 0xf4) {
        n = 4;
        if (c == 0xf0) lo = 0x90;
        if (c == 0xf4) hi = 0x8f;
    } else {
        return 0;
    }
    if (i + n > text.size()) return 0;
    if (b(i + 1) < lo || b(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (b(i + k) < 0x80 || b(i + k) > 0xbf) return 0;
    return n;
}

// U+2028, U+2029 (line breaks) and the bidirectional controls U+202A..E
// and U+2066..9, which would make a terminal show a row in another order.
bool reorders(std::string_view text, std::size_t i, std::size_t n) {
    if (n != 3 || static_cast<unsigned char>(text[i]) != 0xe2) return false;
    const auto b1 = static_cast<unsigned char>(text[i + 1]), b2 = static_cast<unsigned char>(text[i + 2]);
    return (b1 == 0x80 && b2 >= 0xa8 && b2 <= 0xae) || (b1 == 0x81 && b2 >= 0xa6 && b2 <= 0xa9);
}

}  // namespace

std::string printable(std::string_view text, bool keep_newlines) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        char buf[8];
        if (c == '\n' && keep_newlines) {
            out += '\n';
        } else if (c < 0x20 || c == 0x7f) {
            switch (c) {
                case '\n': out += "\\n"; break;
                case '\t': out += "\\t"; break;
                case '\r': out += "\\r"; break;
                case 0x1b: out += "\\e"; break;
                default:
                    std::snprintf(buf, sizeof buf, "\\x%02x", c);
                    out += buf;
            }
        } else if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                   static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(text[i + 1]));
            out += buf;
            ++i;
        } else if (c >= 0x80) {
            // A byte that is not valid UTF-8 as \xNN (a terminal would show a
            // replacement sign, a log would not be UTF-8); line separators and
            // bidirectional controls as \uNNNN (they reorder what is shown).
            const std::size_t n = utf8_length(text, i);
            if (n == 0) {
                std::snprintf(buf, sizeof buf, "\\x%02x", c);
                out += buf;
            } else if (reorders(text, i, n)) {
                const unsigned cp = ((c & 0x0fu) << 12) | ((static_cast<unsigned char>(text[i + 1]) & 0x3fu) << 6) |
                                    (static_cast<unsigned char>(text[i + 2]) & 0x3fu);
                std::snprintf(buf, sizeof buf, "\\u%04x", cp);
                out += buf;
                i += n - 1;
            } else {
                out.append(text.substr(i, n));
                i += n - 1;
            }
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

std::string escaped_name(std::string_view bytes) {
    std::string out;
    out.reserve(bytes.size());
    char buf[8];
    for (std::size_t i = 0; i < bytes.size();) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        const std::size_t n = utf8_length(bytes, i);
        if (c == '\\') {
            out += "\\\\";
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (n == 0 || c < 0x20 || c == 0x7f || reorders(bytes, i, n) ||
                   (n == 2 && c == 0xc2 && static_cast<unsigned char>(bytes[i + 1]) <= 0x9f)) {
            // Not UTF-8, or a control: each byte as \xHH.
            const std::size_t k = n == 0 ? 1 : n;
            for (std::size_t j = 0; j < k; ++j) {
                std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(bytes[i + j]));
                out += buf;
            }
            i += k;
            continue;
        } else {
            out.append(bytes.substr(i, n));
            i += n;
            continue;
        }
        ++i;
    }
    return out;
}

std::string valid_utf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    char buf[8];
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = utf8_length(text, i);
        if (n == 0) {
            std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned char>(text[i]));
            out += buf;
            ++i;
        } else {
            out.append(text.substr(i, n));
            i += n;
        }
    }
    return out;
}

std::string joined(const std::vector<std::string>& parts, std::string_view separator) {
    std::string out;
    for (const auto& p : parts) out += (out.empty() ? "" : std::string(separator)) + p;
    return out;
}

std::string csv_cell(std::string_view text) {
    std::string s(text);
    if (!s.empty() && (s[0] == '=' || s[0] == '+' || s[0] == '-' || s[0] == '@' || s[0] == '\t' || s[0] == '\r')) s = "'" + s;
    if (s.find_first_of(",\"\n\r'") == std::string::npos && s.find('\t') == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace whitted
