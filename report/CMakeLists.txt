# grasp report pages: the page data and writers; the pages' CSS, HTML and JavaScript are real
# files under assets/, embedded into the library at build time, with three.js and its
# OrbitControls from Debian's libjs-three (no download when a page is opened).
find_file(GRASP_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(GRASP_THREE_ORBIT_JS OrbitControls.js
          PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
if(NOT EXISTS "${GRASP_THREE_JS}" OR NOT EXISTS "${GRASP_THREE_ORBIT_JS}")
  message(FATAL_ERROR "three.js not found (/usr/share/javascript/three/three.min.js and "
                      "examples/js/controls/OrbitControls.js): install the Debian package libjs-three")
endif()
file(READ ${GRASP_THREE_JS} three_head LIMIT 200000)
string(REGEX MATCH "REVISION=\"([0-9]+)\"" _ "${three_head}")
set(GRASP_THREE_REVISION "${CMAKE_MATCH_1}")
set(report_assets
  kThreeScript=${GRASP_THREE_JS}
  kOrbitControlsScript=${GRASP_THREE_ORBIT_JS}
  kSvgLabelsScript=${CMAKE_CURRENT_SOURCE_DIR}/assets/svg_labels.js
  kReportCss=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css
  kObjectPageBody=${CMAKE_CURRENT_SOURCE_DIR}/assets/object_page.html
  kScene3dScript=${CMAKE_CURRENT_SOURCE_DIR}/assets/scene3d.js
  kObjectPageScript=${CMAKE_CURRENT_SOURCE_DIR}/assets/object_page.js
  kIndexPageScript=${CMAKE_CURRENT_SOURCE_DIR}/assets/index_page.js
  kGripperPageBody=${CMAKE_CURRENT_SOURCE_DIR}/assets/gripper_page.html
  kGripperPageScript=${CMAKE_CURRENT_SOURCE_DIR}/assets/gripper_page.js
)
set(report_asset_files)
foreach(asset ${report_assets})
  string(REGEX REPLACE "^[^=]*=" "" path "${asset}")
  list(APPEND report_asset_files "${path}")
endforeach()
# "," separates the assets on the command line (";" separates CMake list items)
string(REPLACE ";" "," report_assets_arg "${report_assets}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
          -DNAMESPACE=grasp::report::assets "-DASSETS=${report_assets_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${report_asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the report's assets"
  VERBATIM)

add_library(grasp_report
  assets.cc
  gripper_page.cc
  page_data.cc
  pages.cc
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
)
add_library(grasp::report ALIAS grasp_report)
target_include_directories(grasp_report PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(grasp_report PROPERTIES EXPORT_NAME report)
target_link_libraries(grasp_report PUBLIC grasp::io)
# the licence note the pages carry beside the embedded three.js
target_compile_definitions(grasp_report PRIVATE GRASP_THREE_REVISION="${GRASP_THREE_REVISION}")
