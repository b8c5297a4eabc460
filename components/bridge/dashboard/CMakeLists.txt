# The dashboard conbe-bridge serves at http://HOST:8765/: its npm packages (package-lock.json, npm ci)
# and one esbuild bundle, made at build time into build/share/conbe/dashboard (never committed).
find_program(NPM npm REQUIRED)
set(npm_dir ${CMAKE_BINARY_DIR}/dashboard-npm)
set(out_dir ${CMAKE_BINARY_DIR}/share/conbe/dashboard)
set(npm_stamp ${npm_dir}/node_modules/.package-lock.json)
add_custom_command(OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${npm_dir}
  COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error --prefix ${npm_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "dashboard: npm ci (package-lock.json)")
file(GLOB dashboard_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
add_custom_command(OUTPUT ${out_dir}/app.js ${out_dir}/index.html ${out_dir}/style.css
  COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${npm_dir}/node_modules
          ${npm_dir}/node_modules/.bin/esbuild ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js --bundle --minify
          --format=iife --target=es2020 --log-level=warning --outfile=${out_dir}/app.js
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${out_dir}/index.html
  COMMAND ${CMAKE_COMMAND} -E cat ${npm_dir}/node_modules/uplot/dist/uPlot.min.css ${CMAKE_CURRENT_SOURCE_DIR}/style.css > ${out_dir}/style.css
  DEPENDS ${npm_stamp} ${dashboard_sources} ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CMAKE_CURRENT_SOURCE_DIR}/style.css
  WORKING_DIRECTORY ${npm_dir}
  COMMENT "dashboard: esbuild bundle into share/conbe/dashboard")
add_custom_target(dashboard ALL DEPENDS ${out_dir}/app.js ${out_dir}/index.html ${out_dir}/style.css)
add_dependencies(conbe-bridge dashboard)
