# The run-time data layout (common/paths/share_dir.hpp): binaries in <prefix>/bin, data in
# <prefix>/share/despin/{dds,scenarios,materials.pbtxt,meshes,launch,topology}.
# The build tree mirrors it with links (build/bin + build/share/despin -> the sources), so a
# built binary finds its data exactly as an installed one does, and no binary carries a path.
include(GNUInstallDirs)
set(_share ${CMAKE_BINARY_DIR}/share/despin)
file(MAKE_DIRECTORY ${_share})
foreach(_link IN ITEMS "dds=deploy/dds" "scenarios=deploy/scenarios" "materials.pbtxt=deploy/materials.pbtxt"
                       "meshes=meshes" "topology=deploy/topology" "console=services/console/page")
  string(REPLACE "=" ";" _pair ${_link})
  list(GET _pair 0 _name)
  list(GET _pair 1 _target)
  file(CREATE_LINK ${DESPIN_SOURCE_DIR}/${_target} ${_share}/${_name} SYMBOLIC)
endforeach()

set(_data ${CMAKE_INSTALL_DATADIR}/despin)
install(DIRECTORY deploy/dds/ DESTINATION ${_data}/dds FILES_MATCHING PATTERN "*.xml" PATTERN "README.md")
install(FILES deploy/materials.pbtxt DESTINATION ${_data})
# The operator page of despin-console (docs/console.md): its files, the bundle made by
# install-deps.sh, and the uPlot files it loads from /npm/.
install(FILES services/console/page/index.html services/console/page/console.css services/console/page/console.js
              services/console/page/plots.js services/console/page/commands.js
              services/console/page/alarms.js services/console/page/alarms.css DESTINATION ${_data}/console)
install(DIRECTORY services/console/page/vendor/ DESTINATION ${_data}/console/vendor OPTIONAL)
install(FILES services/console/page/node_modules/uplot/dist/uPlot.iife.min.js
              services/console/page/node_modules/uplot/dist/uPlot.min.css
        DESTINATION ${_data}/console/node_modules/uplot/dist OPTIONAL)
install(DIRECTORY deploy/topology/ DESTINATION ${_data}/topology)
install(DIRECTORY meshes/ DESTINATION ${_data}/meshes
        FILES_MATCHING PATTERN "*.obj" PATTERN "*.mtl" PATTERN "*.gltf" PATTERN "*.bin" PATTERN "*.md"
        PATTERN "generator" EXCLUDE)
# Scenarios: in the source tree they sit in deploy/scenarios/ and name meshes as
# ../../meshes/...; installed they sit in share/despin/scenarios/ beside share/despin/meshes/.
file(GLOB _scenarios ${DESPIN_SOURCE_DIR}/deploy/scenarios/*.pbtxt)
install(CODE "
  foreach(_s IN ITEMS ${_scenarios})
    file(READ \${_s} _text)
    string(REPLACE \"\\\"../../meshes/\" \"\\\"../meshes/\" _text \"\${_text}\")
    get_filename_component(_n \${_s} NAME)
    set(_dst \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_data}/scenarios/\${_n}\")
    file(WRITE \${_dst} \"\${_text}\")
    message(STATUS \"Installing (mesh paths for the install layout): \${_dst}\")
  endforeach()")
# Launch description and systemd templates, with the installed paths (the prefix given at
# install time, `cmake --install build --prefix P`) filled in.
set(_units despin-twin@.service despin-jitter@.service despin-optimiser@.service
           despin-tracer@.service despin-plant@.service despin@.target)
install(CODE "
  foreach(_u IN ITEMS ${_units})
    file(READ \"${DESPIN_SOURCE_DIR}/deploy/launch/\${_u}.in\" _text)
    string(REPLACE \"@CMAKE_INSTALL_FULL_BINDIR@\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\" _text \"\${_text}\")
    string(REPLACE \"@CMAKE_INSTALL_FULL_DATADIR@\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}\" _text \"\${_text}\")
    file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_data}/launch/\${_u}\" \"\${_text}\")
    message(STATUS \"Installing (paths filled in): \${CMAKE_INSTALL_PREFIX}/${_data}/launch/\${_u}\")
  endforeach()")
install(FILES deploy/launch/despin-distributed.launch DESTINATION ${_data}/launch)
install(PROGRAMS deploy/launch/run.sh DESTINATION ${_data}/launch)
