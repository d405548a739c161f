# corvid_viewer: self-contained HTML pages for trajectories. three.js and esbuild come from
# the npm registry, pinned by package.json + package-lock.json and installed with `npm ci`
# into the build folder; esbuild bundles web/viewer.js with three.js into one script, and
# embed_assets.py compiles it and web/template.html into the library, so `corvid view`
# reads no file and fetches nothing at run time.
find_package(nlohmann_json REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(CORVID_NPM npm)
if(NOT CORVID_NPM)
  message(FATAL_ERROR "npm is needed to build the viewer (scripts/install-deps.sh installs it)")
endif()

set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(src ${CMAKE_CURRENT_SOURCE_DIR})
add_custom_command(
  OUTPUT ${npm_dir}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${src}/package.json ${src}/package-lock.json ${npm_dir}
  COMMAND ${CORVID_NPM} ci --no-audit --no-fund --prefer-offline --loglevel=error
  WORKING_DIRECTORY ${npm_dir}
  DEPENDS ${src}/package.json ${src}/package-lock.json
  COMMENT "npm ci: three.js and esbuild for the viewer"
  VERBATIM)
add_custom_command(
  OUTPUT ${npm_dir}/viewer.bundle.js
  COMMAND ${CMAKE_COMMAND} -E copy ${src}/web/viewer.js ${npm_dir}/viewer.js
  COMMAND ${npm_dir}/node_modules/.bin/esbuild viewer.js --bundle --minify --format=iife
          --target=es2020 --legal-comments=none --log-level=warning
          --outfile=viewer.bundle.js
  WORKING_DIRECTORY ${npm_dir}
  DEPENDS ${src}/web/viewer.js ${npm_dir}/node_modules/.package-lock.json
  COMMENT "esbuild: bundling the viewer with three.js"
  VERBATIM)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  COMMAND ${Python3_EXECUTABLE} ${src}/embed_assets.py ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
          template.html=${src}/web/template.html viewer.js=${npm_dir}/viewer.bundle.js
  DEPENDS ${src}/embed_assets.py ${src}/web/template.html ${npm_dir}/viewer.bundle.js
  COMMENT "Embedding the viewer page and script"
  VERBATIM)

add_library(corvid_viewer page.cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
target_link_libraries(corvid_viewer PUBLIC corvid_common nlohmann_json::nlohmann_json)
