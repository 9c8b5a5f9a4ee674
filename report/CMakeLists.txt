# grasp report pages: the page data and writers; the pages' CSS, HTML and JavaScript are real
# files under assets/, embedded into the library at build time.
set(report_assets
  kReportCss=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css
  kObjectPageBody=${CMAKE_CURRENT_SOURCE_DIR}/assets/object_page.html
  kView3dScript=${CMAKE_CURRENT_SOURCE_DIR}/assets/view3d.js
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
  gripper_page.cc
  page_data.cc
  pages.cc
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
)
add_library(grasp::report ALIAS grasp_report)
target_include_directories(grasp_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(grasp_report PUBLIC grasp::io)
