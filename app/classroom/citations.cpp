#include "citations.hpp"

#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/paths.hpp"
#include "gl/shader_source.hpp"

namespace whitted::classroom {

std::string normalise_citation(std::string_view text) {
    std::string out;
    bool space = false;
    for (const char c : text) {
        if (c == '`') continue;
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
            space = true;
            continue;
        }
        if (space && !out.empty()) out += ' ';
        space = false;
        out += c;
    }
    return out;
}

std::string stub_header(const std::filesystem::path& stub, Inputs& inputs) {
    std::istringstream in(inputs.read(stub, "exercise stub", kMaxTextBytes));
    std::string line, header;
    while (std::getline(in, line)) {
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line.compare(first, 2, "//") != 0) continue;  // code, a #define, a blank line
        if (line.find("your code") != std::string::npos) return header;
        header += line.substr(first + 2) + "\n";
    }
    throw InputError({.subject = display_path(stub), .reason = "no \"your code\" marker: the header is the comment before it"});
}

std::string guide_section(const std::filesystem::path& guide, int number, Inputs& inputs) {
    std::istringstream in(inputs.read(guide, "exercise guide", kMaxTextBytes));
    const std::string heading = "## " + std::to_string(number) + ". ";
    std::string line, section;
    bool inside = false;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) {
            if (inside) break;
            inside = line.rfind(heading, 0) == 0;
        }
        if (inside) section += line + "\n";
    }
    if (section.empty()) throw InputError({.subject = display_path(guide), .reason = "no section \"" + heading + "...\""});
    return section;
}

std::vector<std::string> citation_problems(const std::vector<Exercise>& exercises, const std::filesystem::path& guide,
                                           const std::filesystem::path& catalan_guide, Inputs& inputs) {
    std::vector<std::string> problems;
    for (const auto& ex : exercises) {
        const std::string name = "exercise " + std::to_string(ex.number);
        std::string header, section, catalan;
        try {
            header = normalise_citation(stub_header(ex.student, inputs));
            section = normalise_citation(guide_section(guide, ex.number, inputs));
            catalan = normalise_citation(guide_section(catalan_guide, ex.number, inputs));
        } catch (const Error& e) {
            problems.push_back(name + ": " + e.what());
            continue;
        }
        if (ex.told.empty()) problems.push_back(name + ": no \"told\" rules: its views and probe cases cite nothing the student was told");
        for (const auto& rule : ex.told) {
            const std::string en = normalise_citation(rule.en), ca = normalise_citation(rule.ca);
            if (header.find(en) == std::string::npos && section.find(en) == std::string::npos)
                problems.push_back(name + ", rule " + rule.id + ": its \"en\" text \"" + rule.en + "\" is in neither the header of " +
                                   display_path(ex.student) + " nor section " + std::to_string(ex.number) + " of " +
                                   display_path(guide));
            if (catalan.find(ca) == std::string::npos)
                problems.push_back(name + ", rule " + rule.id + ": its \"ca\" text \"" + rule.ca + "\" is not in section " +
                                   std::to_string(ex.number) + " of " + display_path(catalan_guide));
        }
        for (const auto& v : ex.views)
            if (v.told.empty()) problems.push_back(name + ", view " + v.name + ": cites no rule (\"told\": [...] in the manifest)");
        for (const auto& f : ex.probes)
            for (std::size_t c = 0; c < f.cases.size(); ++c)
                if (f.cases[c].told.empty())
                    problems.push_back(name + ", " + f.name + " #" + std::to_string(c) + ": " + f.cases[c].what + " (" +
                                       display_path(f.file) + ", the function with scene " + display_path(f.scene) +
                                       "): cites no rule (\"told\": [...])");
    }
    return problems;
}

}  // namespace whitted::classroom
