// Finding and opening the OpenImageIO plugin (image_plugin_abi.h): the
// library beside the executable, opened on first use.
#pragma once

#include <string>

#include "image_plugin_abi.h"

namespace whitted {

// The plugin's file name, and where whitted looks for it: ../lib/ next to
// the executable's directory (build/lib for build/bin/whitted), then the
// executable's own directory.
inline constexpr const char* kImagePluginName = "libwhitted_oiio.so";

// The loaded plugin. `need` says what it is wanted for ("reading x.hdr (a
// .hdr file)"); when it cannot be loaded, throws EnvironmentError naming
// that, the paths tried, why, and the fix.
const whitted_image_plugin& image_plugin(const std::string& need);

}  // namespace whitted
