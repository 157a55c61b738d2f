# `npm ci` for the viewer's packages (render/CMakeLists.txt), run as cmake -P in the folder that
# holds the copied package.json and package-lock.json. Packages come from npm's cache where it has
# them (--prefer-offline), so a build works without the network once they have been fetched once;
# where the cache lacks one and the registry cannot be reached, the build stops and says what to do.
# -DNPM=the npm program -DBUILD_DIR=the build folder (for the message)
execute_process(COMMAND ${NPM} ci --prefer-offline --no-audit --no-fund --loglevel=error
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(status EQUAL 0)
  return()
endif()
# npm's codes for a registry it cannot reach, and for a package it may not fetch (--offline).
if(output MATCHES "ENOTCACHED|ECONNREFUSED|ENOTFOUND|EAI_AGAIN|ETIMEDOUT|ECONNRESET|ENETUNREACH|EHOSTUNREACH")
  message(FATAL_ERROR "${output}\nrubicon's viewer needs npm packages (three.js, esbuild and the browser tests' tools, "
    "render/viewer/package-lock.json) that npm's cache does not hold, and the npm registry cannot be reached. "
    "Once online, run `cmake --build ${BUILD_DIR} --target viewer_npm_packages` (or the whole build): npm keeps the "
    "packages in its cache (npm config get cache), and builds after that work offline (docs/building.md).")
endif()
message(FATAL_ERROR "${output}\nnpm ci failed (exit ${status}) installing the viewer's packages (render/viewer/package-lock.json)")
