# The page of `whitted serve`: npm ci from the lockfile (into the build tree,
# never the source tree), then esbuild bundles src/ into build/web/
# (index.html, app.js, editor.js, preview-worker.js, app.css), which whitted serve reads and cmake
# --install puts in share/whitted/web. Nothing is fetched at run time.
set(WEB_NPM ${CMAKE_BINARY_DIR}/web-npm)
set(WEB_OUT ${CMAKE_BINARY_DIR}/web)
add_custom_command(
  OUTPUT ${WEB_NPM}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${WEB_NPM}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${WEB_NPM}
  COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --ignore-scripts --loglevel=error
  WORKING_DIRECTORY ${WEB_NPM}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci: the page's packages from app/web/package-lock.json"
  VERBATIM)
file(GLOB WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
add_custom_command(
  OUTPUT ${WEB_OUT}/index.html ${WEB_OUT}/app.js ${WEB_OUT}/editor.js ${WEB_OUT}/preview-worker.js ${WEB_OUT}/app.css
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --out ${WEB_OUT} --modules ${WEB_NPM}/node_modules
  DEPENDS ${WEB_NPM}/node_modules/.package-lock.json ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${WEB_SOURCES}
  COMMENT "esbuild: bundling the page of whitted serve"
  VERBATIM)
add_custom_target(whitted_web ALL DEPENDS ${WEB_OUT}/index.html ${WEB_OUT}/app.js ${WEB_OUT}/editor.js ${WEB_OUT}/preview-worker.js ${WEB_OUT}/app.css)
install(FILES ${WEB_OUT}/index.html ${WEB_OUT}/app.js ${WEB_OUT}/editor.js ${WEB_OUT}/preview-worker.js ${WEB_OUT}/app.css DESTINATION share/whitted/web)
