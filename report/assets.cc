#include "report/assets.h"

namespace grasp::report::assets {

const char kThreeRevision[] = GRASP_THREE_REVISION;

std::string Scene3dScripts() {
  std::string html;
  html += "<!-- three.js r" GRASP_THREE_REVISION
          " (https://threejs.org) and its OrbitControls, from Debian's libjs-three: "
          "MIT licence, copyright 2010-2019 the three.js authors -->\n";
  html += "<script>\n\n" + std::string(kThreeScript) + "\n</script>\n";
  html += "<script>\n\n" + std::string(kOrbitControlsScript) + "\n</script>\n";
  html += "<script>\n\n" + std::string(kSvgLabelsScript) + "</script>\n";
  html += "<script>\n\n" + std::string(kScene3dScript) + "</script>\n";
  return html;
}

}  // namespace grasp::report::assets
