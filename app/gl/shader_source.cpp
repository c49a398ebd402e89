#include "shader_source.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "core/error.hpp"

namespace whitted::gl {
namespace {

struct Assembler {
    ShaderSource out;
    std::vector<std::filesystem::path> open;  // include stack, for cycle detection

    void add(const std::filesystem::path& file, const std::string& from) {
        std::filesystem::path canonical = std::filesystem::weakly_canonical(file);
        for (const auto& f : open)
            if (f == canonical) throw InputError(from + ": #include cycle through " + display_path(file));
        std::ifstream in(file);
        if (!in) throw InputError(from + ": cannot open shader file " + display_path(file));
        open.push_back(canonical);
        out.files.push_back(canonical);
        const int index = static_cast<int>(out.names.size());
        out.names.push_back(display_path(file));
        out.text += "#line 1 " + std::to_string(index) + "\n";
        std::string line;
        int number = 0;
        static const std::regex include_re(R"(^\s*#\s*include\s*(.*)$)");
        static const std::regex quoted_re(R"re(^"([^"]+)"\s*(//.*)?$)re");
        while (std::getline(in, line)) {
            ++number;
            std::smatch m;
            if (std::regex_match(line, m, include_re)) {
                std::string arg = m[1].str();
                std::smatch q;
                std::string where = display_path(file) + ":" + std::to_string(number);
                if (!std::regex_match(arg, q, quoted_re))
                    throw InputError(where + ": malformed #include; write #include \"file.glsl\"");
                add(file.parent_path() / q[1].str(), where);
                out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
            } else {
                out.text += line + "\n";
            }
        }
        open.pop_back();
    }
};

}  // namespace

ShaderSource assemble_shader(const std::filesystem::path& file, const std::string& prelude,
                             const std::string& version_line) {
    Assembler a;
    a.out.text = version_line + "\n#line 1 0\n" + prelude + "\n";
    a.out.names.push_back("<defines>");
    a.add(file, display_path(file));
    return std::move(a.out);
}

std::string map_info_log(const std::string& log, const ShaderSource& source) {
    static const std::regex mesa_re(R"(^(\d+):(\d+)\((\d+)\):)");
    static const std::regex nvidia_re(R"(^(\d+)\((\d+)\) ?:)");
    std::istringstream in(log);
    std::string line, result;
    while (std::getline(in, line)) {
        std::smatch m;
        auto name = [&](const std::string& idx) {
            std::size_t k = std::stoul(idx);
            return k < source.names.size() ? source.names[k] : "<source " + idx + ">";
        };
        if (std::regex_search(line, m, mesa_re))
            line = name(m[1]) + ":" + m[2].str() + ":" + m[3].str() + ":" + m.suffix().str();
        else if (std::regex_search(line, m, nvidia_re))
            line = name(m[1]) + ":" + m[2].str() + ":" + m.suffix().str();
        if (!line.empty()) result += line + "\n";
    }
    return result;
}

std::filesystem::path shader_dir() {
    auto ok = [](const std::filesystem::path& d) {
        std::error_code ec;
        return std::filesystem::is_regular_file(d / "whitted.frag.glsl", ec);
    };
    if (const char* env = std::getenv("WHITTED_SHADER_DIR"); env && *env) {
        if (ok(env)) return env;
        throw EnvironmentError(std::string("WHITTED_SHADER_DIR=") + env + " holds no whitted.frag.glsl");
    }
    std::error_code ec;
    auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        auto installed = exe.parent_path().parent_path() / "share" / "whitted" / "shaders";
        if (ok(installed)) return installed;
    }
    std::filesystem::path source_tree = WHITTED_SOURCE_SHADER_DIR;
    if (ok(source_tree)) return source_tree;
    throw EnvironmentError("cannot find the shaders (whitted.frag.glsl); set WHITTED_SHADER_DIR to the shaders/ directory");
}

std::string display_path(const std::filesystem::path& p) {
    std::error_code ec;
    auto rel = std::filesystem::proximate(p, ec);
    if (ec || rel.empty()) return p.string();
    std::string r = rel.string();
    return r.size() < p.string().size() ? r : p.string();
}

}  // namespace whitted::gl
