// Scripted viewer sessions (--script FILE), for tests and demos: one command
// per line, '#' starts a comment.
//
//   frames N              render N frames (the first after a change is the
//                         scene's aa grid; later ones refine it)
//   depth D | aa N | min_weight W
//   toggle shadows|reflection|refraction|panorama on|off
//   orbit YAW PITCH       degrees, about look_at
//   pan RIGHT UP          fractions of the viewing distance
//   zoom FACTOR           < 1 moves closer
//   reset                 the scene file's camera
//   light I X Y Z         move light I
//   inspect X Y           open the ray inspector on image pixel (X, Y)
//   screenshot PATH       write the current picture (.png or .exr)
//   window_shot PATH      write the whole window, panel included
//   wait_reload SECONDS   wait until a watched file changes and is reloaded
//   touch PATH            give a file a new modification time (a reload, for soak tests)
//   mark_memory           record the resident memory (the summary's rss_kb_marks)
//   course all|shadow|index|tir on|off   the course model, or one of its simplifications
//   measure_course        measure the course model against the spec's (the summary's course_cost)
//   quit
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace whitted::viewer {

struct ScriptCommand {
    std::string name;
    std::vector<std::string> args;
    int line = 0;
};

// Parses and checks every line; throws Error(Usage) naming file:line.
std::vector<ScriptCommand> load_script(const std::filesystem::path& file);

}  // namespace whitted::viewer
