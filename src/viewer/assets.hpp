#pragma once
/// @file
/// The viewer's web assets, embedded into the corvid binary at build time (three.js and the
/// viewer script bundled by esbuild from the npm packages pinned in src/viewer/package.json).

#include <string>

namespace corvid::viewer {

/// "template.html" (the page with @CORVID_TITLE@, @CORVID_DATA@, @CORVID_BUNDLE@ slots) or
/// "viewer.js" (the bundled script); an empty string for any other name.
const std::string& asset(const std::string& name);

}  // namespace corvid::viewer
