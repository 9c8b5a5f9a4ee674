// End-to-end tests of `grasp report`: the real binary on a plan of the can and on bad inputs,
// and the pages in headless Chromium (tests/report/browser_check.py).

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_test.h"
#include "test_common.h"

namespace {

constexpr const char* kChromium = "/usr/bin/chromium";
constexpr const char* kChromedriver = "/usr/bin/chromedriver";

/// Plans on `mesh` (small and quick) into in/NAME and returns its path.
std::string Plan(const Scratch& scratch, const std::string& name, const std::string& mesh,
                 const std::string& size = "--samples 60 --top 6") {
  const std::string path = scratch.in(name);
  const Run run = RunGrasp(
      scratch, "plan --mesh " + Quote(mesh) + " " + size + " --quiet --out " + Quote(path));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  return path;
}

std::string CanPlan(const Scratch& scratch) {
  return Plan(scratch, "can.json", grasp::testing::SourceFile("data/can.obj"));
}

/// Checks a bad input: exit code 2, one error line naming `expected`, nothing in out/.
void CheckRejected(const Scratch& scratch, const std::string& args, const std::string& expected) {
  const Run run = RunGrasp(scratch, "report " + args);
  INFO("args: " << args << "\nstderr: " << run.err);
  grasp::apps::testing::CheckErrorLine(run, "grasp report: error: ", expected);
  CHECK(scratch.OutFiles().empty());
}

/// What browser_check.py printed for each page, by page path.
struct BrowserRun {
  int code = -1;
  std::string skipped;  ///< the SKIPPED line, if any
  std::map<std::string, json> pages;
};

BrowserRun CheckInBrowser(const Scratch& scratch, const std::vector<std::string>& pages,
                          const std::string& extra = "") {
  std::string command =
      "python3 " + Quote(grasp::testing::SourceFile("tests/report/browser_check.py")) + " " + extra;
  for (const std::string& page : pages) command += " " + Quote(page);
  const std::string out = scratch.root("browser.txt");
  command += " > " + Quote(out) + " 2> " + Quote(scratch.root("browser_err.txt"));
  const int status = std::system(command.c_str());
  BrowserRun run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::istringstream lines(ReadFile(out));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("SKIPPED:", 0) == 0) {
      run.skipped = line;
    } else if (!line.empty()) {
      const json page = json::parse(line);
      run.pages[page["page"].get<std::string>()] = page;
    }
  }
  INFO("stderr: " << ReadFile(scratch.root("browser_err.txt")));
  CHECK((run.code == 0 || run.code == 1));
  return run;
}

/// The elements the page recorded, by id (or by class and plane/metric).
std::vector<json> ElementsOf(const json& page, const std::string& cls) {
  std::vector<json> found;
  for (const json& e : page["elements"]) {
    if (e["class"].is_string() && e["class"] == cls) found.push_back(e);
  }
  return found;
}

json ElementById(const json& page, const std::string& id) {
  for (const json& e : page["elements"]) {
    if (e["id"].is_string() && e["id"] == id) return e;
  }
  return nullptr;
}

int IntOf(const json& element, const char* key) {
  if (!element.is_object() || !element.contains(key)) return -1;
  return std::stoi(element[key].get<std::string>());
}

/// A WebGL view drew: meshes, at least `triangles` triangles by three.js's count, and pixels
/// read back both of the white background and differing from it (2% of the canvas each).
void CheckWebGlDrawn(const json& view, int triangles) {
  INFO(view.dump());
  CHECK(IntOf(view, "draws") >= 1);
  CHECK(IntOf(view, "meshes") > 0);
  CHECK(IntOf(view, "renderedTriangles") >= triangles);
  CHECK(IntOf(view, "pixels") > 0);
  CHECK(IntOf(view, "nonblank") > IntOf(view, "pixels") / 50);
  CHECK(IntOf(view, "background") > IntOf(view, "pixels") / 50);
}

bool BrowserInstalled() {
  return fs::exists(kChromium) && fs::exists(kChromedriver) &&
         std::system("python3 -c '' 2>/dev/null") == 0;
}

}  // namespace

/// Skips the test (GRASP_SKIP) when Chromium, its driver or python3 is missing.
#define GRASP_REQUIRE_BROWSER()                                                   \
  if (!BrowserInstalled()) {                                                      \
    GRASP_SKIP("needs " << kChromium << ", " << kChromedriver << " and python3"); \
  }

TEST_CASE("grasp report: a plan of the can gives an index and an object page", "[apps][report]") {
  Scratch scratch;
  const std::string plan = CanPlan(scratch);
  const Run run =
      RunGrasp(scratch, "report --plan " + Quote(plan) + " --out " + Quote(scratch.out("report")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  CHECK(run.err.empty());
  CHECK(run.out.find("wrote") != std::string::npos);
  CHECK(fs::is_regular_file(scratch.out("report/index.html")));
  CHECK(fs::is_regular_file(scratch.out("report/can.html")));
  CHECK(scratch.OutFiles() == std::vector<std::string>{"report"});
  const std::string index = ReadFile(scratch.out("report/index.html"));
  CHECK(index.find("href=\"can.html\"") != std::string::npos);
  // the Panda's grip force gives newtons
  CHECK(ReadFile(scratch.out("report/can.html")).find(" N)") != std::string::npos);

  // a second run replaces the report; --quiet prints nothing
  const Run again = RunGrasp(scratch, "report --quiet --top 2 --plan " + Quote(plan) + " --out " +
                                          Quote(scratch.out("report")));
  CHECK(again.code == 0);
  CHECK(again.out.empty());
}

TEST_CASE("grasp report: --help names the options", "[apps][report]") {
  Scratch scratch;
  const Run run = RunGrasp(scratch, "report --help");
  CHECK(run.code == 0);
  for (const char* option : {"--plan", "--out", "--top", "--quiet", "Exit codes"}) {
    CHECK(run.out.find(option) != std::string::npos);
  }
  CHECK(RunGrasp(scratch, "--help").out.find("report") != std::string::npos);
}

TEST_CASE("grasp report: bad input is one line, exit code 2 and no output", "[apps][report]") {
  Scratch scratch;
  const std::string out = " --out " + Quote(scratch.out("report"));
  CheckRejected(scratch, "--plan " + Quote(scratch.in("missing.json")) + out, "does not exist");
  CheckRejected(scratch, "--plan " + Quote(scratch.Write("bad.json", "{\"object\": ")) + out,
                "invalid JSON");
  CheckRejected(scratch, "--plan " + Quote(scratch.Write("list.json", "[1, 2]")) + out,
                "JSON object");

  // a plan without grasps, and one whose mesh is gone
  json doc = json::parse(ReadFile(CanPlan(scratch)));
  json empty = doc;
  empty["grasps"] = json::array();
  CheckRejected(scratch, "--plan " + Quote(scratch.Write("empty.json", empty.dump())) + out,
                "object 'can': the plan has no grasps");
  json moved = doc;
  moved["object"]["mesh"]["path"] = scratch.in("gone.obj");
  CheckRejected(scratch, "--plan " + Quote(scratch.Write("moved.json", moved.dump())) + out,
                "object 'can': cannot read mesh '" + scratch.in("gone.obj") + "'");

  // unwritable --out: under a file, and an existing file
  const std::string good = scratch.Write("good.json", doc.dump());
  const std::string file = scratch.Write("file.txt", "x");
  CheckRejected(scratch, "--plan " + Quote(good) + " --out " + Quote(file + "/report"),
                "does not exist");
  CheckRejected(scratch, "--plan " + Quote(good) + " --out " + Quote(file), "not a directory");
  CheckRejected(scratch, "--plan " + Quote(good), "--out is required");
  CheckRejected(scratch, "--plan " + Quote(good) + " --top 0" + out, "--top 0");
}

TEST_CASE("grasp report: the pages draw in headless Chromium without console errors",
          "[apps][report][browser]") {
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  const std::string plan = CanPlan(scratch);
  const json doc = json::parse(ReadFile(plan));
  const Run run = RunGrasp(
      scratch, "report --quiet --plan " + Quote(plan) + " --out " + Quote(scratch.out("report")));
  REQUIRE(run.code == 0);
  const std::string index = scratch.out("report/index.html");
  const std::string can = scratch.out("report/can.html");
  fs::create_directories(scratch.out("shots"));
  const BrowserRun browser =
      CheckInBrowser(scratch, {index, can}, "--drag --screenshot " + Quote(scratch.out("shots")));
  // the other top grasps on demand: the box clicked, then one of them clicked in the 3-D view
  const BrowserRun others = CheckInBrowser(
      scratch, {can}, "--click '#show-others' --click-pick view-3d --resize 700,600");
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 0);
  REQUIRE(browser.pages.count(index) == 1);
  REQUIRE(browser.pages.count(can) == 1);
  for (const auto& [path, page] : browser.pages) {
    INFO(page.dump());
    CHECK(page["ready"] == true);
    for (const json& entry : page["console"]) {
      CHECK(entry["level"] != "SEVERE");
      CHECK(entry["level"] != "WARNING");
    }
  }
  CHECK(IntOf(ElementById(browser.pages.at(index), "objects"), "rows") == 1);

  // what the object page drew
  const json& page = browser.pages.at(can);
  INFO(page.dump());
  const int triangles = doc["object"]["mesh"]["triangles"];
  const int grasps = static_cast<int>(doc["grasps"].size());
  REQUIRE(grasps == 6);
  REQUIRE(others.pages.count(can) == 1);
  CHECK(others.pages.at(can)["clicked"] == json::array({"#show-others"}));
  for (const char* id : {"view-3d", "view-front", "view-side", "view-top"}) {
    const json view = ElementById(page, id);
    CHECK(IntOf(view, "triangles") == triangles);
    // the highlighted grasp drawn solid: the panda's three boxes; the others on demand
    CHECK(IntOf(view, "gripperTriangles") == 36);
    CHECK(IntOf(view, "grasps") == 1);
    CHECK(IntOf(ElementById(others.pages.at(can), id), "grasps") == grasps);
    CHECK(IntOf(view, "contacts") == static_cast<int>(doc["grasps"][0]["contacts"].size()));
    CHECK(IntOf(view, "worst") == 1);
    CheckWebGlDrawn(view, triangles + 36);
  }
  // the 3-D view fills the content's width (the browser window is 1200 pixels wide)
  CHECK(IntOf(ElementById(page, "view-3d"), "width") > 1000);
  CHECK(IntOf(ElementById(page, "view-front"), "width") == 250);
  // and follows the window when it is resized (to 700 pixels: redrawn narrower)
  CHECK(IntOf(ElementById(others.pages.at(can), "view-3d"), "width") < 700);
  CHECK(IntOf(ElementById(others.pages.at(can), "view-3d"), "width") > 500);
  CHECK(IntOf(ElementById(others.pages.at(can), "view-front"), "width") == 250);
  CHECK(IntOf(ElementById(page, "view-front"), "pixels") == 250 * 250);
  // screenshots, decoded: the page and its 3-D view show shaded meshes (many colours)
  const json& shots = page["screenshots"];
  REQUIRE(shots.contains("view-3d"));
  CHECK(shots["page"]["colors"].get<int>() > 200);
  CHECK(shots["view-3d"]["colors"].get<int>() > 200);
  CHECK(shots["view-3d"]["width"].get<int>() > 1000);
  CHECK(fs::file_size(shots["view-3d"]["path"].get<std::string>()) > 1000);
  // a click on another grasp's gripper in the 3-D view selects it: the views and the table
  const json& picked = others.pages.at(can)["picked"];
  REQUIRE(picked.size() == 1);
  const int pick = std::stoi(picked[0]["pick"].get<std::string>());
  CHECK(pick > 0);
  CHECK(pick < grasps);
  CHECK(IntOf(ElementById(page, "grasp-table"), "selected") == 0);
  CHECK(IntOf(ElementById(others.pages.at(can), "grasp-table"), "selected") == pick);
  CHECK(IntOf(ElementById(others.pages.at(can), "view-top"), "selected") == pick);
  CHECK(IntOf(ElementById(others.pages.at(can), "view-3d"), "contacts") ==
        static_cast<int>(doc["grasps"][pick]["contacts"].size()));
  const std::vector<json> sections = ElementsOf(page, "section");
  REQUIRE(sections.size() == 3);
  for (const json& section : sections) {
    CHECK(IntOf(section, "points") == 360);
    // no label overlaps another (ring values, axis letters, the minimum's note)
    CHECK(IntOf(section, "overlaps") == 0);
  }
  CHECK(IntOf(ElementById(page, "surface-3d"), "triangles") > 0);
  CheckWebGlDrawn(ElementById(page, "surface-3d"),
                  IntOf(ElementById(page, "surface-3d"), "triangles"));
  const std::vector<json> histograms = ElementsOf(page, "histogram");
  REQUIRE(histograms.size() == 3);
  for (const json& histogram : histograms) CHECK(IntOf(histogram, "bars") > 0);
  CHECK(IntOf(ElementById(page, "grasp-table"), "rows") == grasps);
  CHECK(ElementsOf(page, "validation").empty());  // nothing simulated
  // dragging the rotatable views redrew them, without console errors (checked above)
  CHECK(page["dragged"] == json::array({"view-3d", "surface-3d"}));
  CHECK(IntOf(ElementById(page, "view-3d"), "draws") > 1);
  CHECK(IntOf(ElementById(page, "surface-3d"), "draws") > 1);
  CHECK(IntOf(ElementById(page, "view-front"), "draws") == 1);
}

TEST_CASE("grasp gripper show: the gripper page draws its meshes with WebGL in headless Chromium",
          "[apps][report][browser]") {
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  const std::string page_path = scratch.out("panda.html");
  const Run run = RunGrasp(scratch, "gripper show " +
                                        Quote(grasp::testing::SourceFile("configs/grippers/panda.yaml")) +
                                        " --out " + Quote(page_path));
  INFO(run.err);
  REQUIRE(run.code == 0);
  const BrowserRun browser = CheckInBrowser(scratch, {page_path}, "--drag");
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 0);
  const json& page = browser.pages.at(page_path);
  INFO(page.dump());
  CHECK(page["ready"] == true);
  CHECK(page["console"].empty());
  // the panda's palm and two fingers: three boxes, 12 triangles each
  for (const char* id : {"view-3d", "view-front", "view-side", "view-top"}) {
    CHECK(IntOf(ElementById(page, id), "triangles") == 36);
    CHECK(IntOf(ElementById(page, id), "parts") == 3);
    CheckWebGlDrawn(ElementById(page, id), 36);
  }
  CHECK(page["dragged"] == json::array({"view-3d"}));
  CHECK(IntOf(ElementById(page, "view-3d"), "draws") > 1);
  CHECK(IntOf(ElementById(page, "view-front"), "draws") == 1);
}

TEST_CASE("grasp report --validation: a plan's simulated grasps beside the prediction",
          "[apps][report][validate]") {
  Scratch scratch;
  const std::string plan = Plan(scratch, "can.json", grasp::testing::SourceFile("data/can.obj"),
                                "--samples 40 --top 3 --threads 1");
  const std::string validation = scratch.in("v.json");
  const Run validate = RunGrasp(
      scratch, "validate --plan " + Quote(plan) +
                   " --top 2 --shake-cycles 1 --push-rate 20 --quiet --out " + Quote(validation));
  INFO("stderr: " << validate.err);
  REQUIRE(validate.code == 0);
  const json validations = json::parse(ReadFile(validation))["validations"];
  REQUIRE(validations.size() == 2);
  // bad input: a database, another object, a rank the plan lacks
  const std::string out = " --out " + Quote(scratch.out("bad"));
  CheckRejected(scratch,
                "--db " + Quote(scratch.in("x.db")) + " --validation " + Quote(validation) + out,
                "--validation belongs to a --plan");
  json other = json::parse(ReadFile(validation));
  other["objects"][0]["name"] = "mug";
  CheckRejected(scratch,
                "--plan " + Quote(plan) + " --validation " +
                    Quote(scratch.Write("other.json", other.dump())) + out,
                "no validations of object 'can'");
  json rank = json::parse(ReadFile(validation));
  rank["objects"][0]["validations"][0]["rank"] = 17;
  CheckRejected(scratch,
                "--plan " + Quote(plan) + " --validation " +
                    Quote(scratch.Write("rank.json", rank.dump())) + out,
                "grasp rank 17, which the plan does not have");
  CheckRejected(
      scratch,
      "--plan " + Quote(plan) + " --validation " + Quote(scratch.Write("plain.json", "{}")) + out,
      "not a 'grasp validate' document");

  const Run run =
      RunGrasp(scratch, "report --quiet --plan " + Quote(plan) + " --validation " +
                            Quote(validation) + " --out " + Quote(scratch.out("report")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  int held = 0;
  for (const json& v : validations) held += v["hold_success"].get<bool>() ? 1 : 0;
  const std::string index = ReadFile(scratch.out("report/index.html"));
  CHECK(index.find("<th>held in simulation</th>") != std::string::npos);
  CHECK(index.find("<td>" + std::to_string(held) + " of 2</td>") != std::string::npos);

  // drawn: one mark per simulated grasp with a push
  if (!BrowserInstalled()) {
    GRASP_NOT_CHECKED("the drawing: needs " << kChromium << " and " << kChromedriver);
    return;
  }
  const std::string page_path = scratch.out("report/can.html");
  const BrowserRun browser = CheckInBrowser(scratch, {page_path});
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 0);
  REQUIRE(browser.pages.count(page_path) == 1);
  const json& page = browser.pages.at(page_path);
  INFO(page.dump());
  const std::vector<json> plots = ElementsOf(page, "validation");
  REQUIRE(plots.size() == 1);
  int pushed = 0, slipped = 0;
  for (const json& v : validations) {
    if (v["status"] == "ok") {
      ++pushed;
      slipped += v["breaking_force"].is_number() ? 1 : 0;
    }
  }
  CHECK(IntOf(plots[0], "points") == pushed);
  CHECK(IntOf(plots[0], "slipped") == slipped);
}

TEST_CASE("grasp report: the browser check reports a page whose script throws",
          "[apps][report][browser]") {
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  const std::string broken = scratch.Write(
      "broken.html",
      "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><link rel=\"icon\" href=\"data:,\">"
      "<title>broken</title></head><body><canvas id=\"c\"></canvas><script>"
      "null.draw(); document.body.dataset.ready = '1';</script></body></html>");
  const BrowserRun browser = CheckInBrowser(scratch, {broken}, "--timeout 3");
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 1);
  REQUIRE(browser.pages.count(broken) == 1);
  const json& page = browser.pages.at(broken);
  INFO(page.dump());
  CHECK(page["ready"] == false);
  // not waited for: the error in the console ends the wait
  CHECK(page["error"] == "not ready: the page logged an error");
  bool severe = false;
  for (const json& entry : page["console"]) {
    severe = severe || (entry["level"] == "SEVERE" &&
                        entry["message"].get<std::string>().find("TypeError") != std::string::npos);
  }
  CHECK(severe);
}

TEST_CASE("grasp report: the browser check bounds each page and goes on after one that hangs",
          "[apps][report][browser]") {
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  auto page = [&](const std::string& name, const std::string& script) {
    return scratch.Write(name,
                         "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><link rel=\"icon\" "
                         "href=\"data:,\"><title>" +
                             name + "</title></head><body><script>" + script +
                             "</script></body></html>");
  };
  // a script that never ends (the page never loads), one that gets ready a second after loading
  // (the wait is for the page's signal, not a fixed time), one ready at once
  const std::string hang = page("hang.html", "while (true) {}");
  const std::string late = page("late.html",
                                "setTimeout(function () { document.body.dataset.ready = '1'; }, "
                                "1000);");
  const std::string ready = page("ready.html", "document.body.dataset.ready = '1';");
  const BrowserRun browser = CheckInBrowser(scratch, {hang, late, ready}, "--timeout 3");
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 1);
  REQUIRE(browser.pages.size() == 3);
  CHECK(browser.pages.at(hang)["ready"] == false);
  CHECK(browser.pages.at(hang)["error"] == "not loaded within 3 s");
  // named on stderr too
  const std::string err = ReadFile(scratch.root("browser_err.txt"));
  INFO("stderr: " << err);
  CHECK(err.rfind("browser_check: " + hang + ": not loaded within 3 s (", 0) == 0);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  for (const std::string& path : {late, ready}) {
    INFO(browser.pages.at(path).dump());
    CHECK(browser.pages.at(path)["ready"] == true);
    CHECK(browser.pages.at(path)["error"].is_null());
    CHECK(browser.pages.at(path)["console"].empty());
  }
}

TEST_CASE("grasp report: a YCB banana (16k triangles) draws every triangle",
          "[apps][report][browser][shared]") {
  GRASP_REQUIRE_SHARED(mesh, "meshes/ycb/011_banana/textured.obj");
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  const std::string plan = Plan(scratch, "banana.json", mesh, "--samples 40 --top 4");
  const json doc = json::parse(ReadFile(plan));
  const Run run = RunGrasp(
      scratch, "report --quiet --plan " + Quote(plan) + " --out " + Quote(scratch.out("report")));
  REQUIRE(run.code == 0);
  // named after its folder, not its file
  CHECK(doc["object"]["name"] == "011_banana");
  const std::string page_path = scratch.out("report/011_banana.html");
  const BrowserRun browser = CheckInBrowser(scratch, {page_path});
  REQUIRE(browser.pages.count(page_path) == 1);
  const json& page = browser.pages.at(page_path);
  INFO(page.dump().substr(0, 2000));
  CHECK(page["ready"] == true);
  CHECK(page["console"].empty());
  CHECK(IntOf(ElementById(page, "view-3d"), "triangles") == doc["object"]["mesh"]["triangles"]);
  CHECK(IntOf(ElementById(page, "grasp-table"), "rows") == static_cast<int>(doc["grasps"].size()));
}

TEST_CASE("grasp report --db: a page per object of a database, drawn in headless Chromium",
          "[apps][report][browser]") {
  Scratch scratch;
  fs::create_directories(scratch.in("objects/parts"));
  fs::copy_file(grasp::testing::SourceFile("data/can.obj"), scratch.in("objects/can.obj"));
  fs::copy_file(grasp::testing::SourceFile("data/bracket.obj"),
                scratch.in("objects/parts/bracket.obj"));
  const std::string db = Quote(scratch.out("grasps.sqlite"));
  REQUIRE(RunGrasp(scratch, "db build --quiet --meshes " + Quote(scratch.in("objects")) + " --db " +
                                db + " --samples 60 --top 4")
              .code == 0);
  const Run run = RunGrasp(scratch, "report --db " + db + " --out " + Quote(scratch.out("report")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  CHECK(run.out.find("2 object pages") != std::string::npos);
  // bad selections: one line, exit code 2, no report
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--object nothing", "named 'nothing'"},
           {"--run 5", "in run 5"},
           {"--plan x.json", "either --plan or --db"}}) {
    const Run bad =
        RunGrasp(scratch, "report --db " + db + " " + args + " --out " + Quote(scratch.out("r2")));
    INFO(args);
    grasp::apps::testing::CheckErrorLine(bad, "grasp report: error: ", expected);
    CHECK_FALSE(fs::exists(scratch.out("r2")));
  }
  GRASP_REQUIRE_BROWSER();
  std::vector<std::string> pages = {scratch.out("report/index.html")};
  for (const auto& entry : fs::directory_iterator(scratch.out("report"))) {
    if (entry.path().filename() != "index.html" && entry.path().extension() == ".html") {
      pages.push_back(entry.path().string());
    }
  }
  REQUIRE(pages.size() == 3);
  const BrowserRun browser = CheckInBrowser(scratch, pages);
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 0);
  REQUIRE(browser.pages.size() == 3);
  for (const auto& [path, page] : browser.pages) {
    INFO(path << ": " << page.dump());
    CHECK(page["ready"] == true);
    for (const json& entry : page["console"]) CHECK(entry["level"] != "SEVERE");
    if (fs::path(path).filename() == "index.html") {
      CHECK(IntOf(ElementById(page, "objects"), "rows") == 2);
    } else {
      CHECK(IntOf(ElementById(page, "view-3d"), "triangles") > 0);
      CHECK(IntOf(ElementById(page, "view-3d"), "grasps") == 1);
      CHECK(IntOf(ElementById(page, "view-3d"), "gripperTriangles") > 0);
      CHECK(IntOf(ElementById(page, "grasp-table"), "rows") == 4);
      CHECK(ElementsOf(page, "section").size() == 3);
    }
  }
}

TEST_CASE("grasp bench --html: the comparison page draws in headless Chromium",
          "[apps][bench][browser]") {
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  std::ofstream(scratch.in("jaw.yaml")) << "gripper: panda\nsamples: 40\ntop: 4\n";
  std::ofstream(scratch.in("sets.yaml")) << "sampler: contact_set\nsamples: 40\ntop: 4\n";
  const Run run = RunGrasp(
      scratch, "bench --quiet --objects " + Quote(grasp::testing::SourceFile("data/can.obj")) +
                   " --config " + Quote(scratch.in("jaw.yaml")) + " --config " +
                   Quote(scratch.in("sets.yaml")) + " --html " + Quote(scratch.out("bench.html")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const BrowserRun browser = CheckInBrowser(scratch, {scratch.out("bench.html")});
  REQUIRE(browser.pages.size() == 1);
  const json& page = browser.pages.begin()->second;
  INFO(page.dump());
  CHECK(page["ready"] == true);
  for (const json& entry : page["console"]) CHECK(entry["level"] != "SEVERE");
  int charts = 0;
  for (const json& e : page["elements"]) {
    if (!e.contains("chart")) continue;
    ++charts;
    // two configs on one object: two bars or points per chart (a statistic may be undefined)
    const int drawn = IntOf(e, e["chart"] == "bars" ? "bars" : "points");
    CHECK(drawn >= 1);
    CHECK(drawn <= 2);
  }
  CHECK(charts >= 10);
}

TEST_CASE("every YCB object: database, report, and every page drawn in headless Chromium",
          "[apps][report][browser][db]") {
  GRASP_REQUIRE_SHARED(ycb, "meshes/ycb");
  Scratch scratch;
  const std::string db = Quote(scratch.out("ycb.sqlite"));
  const Run build = RunGrasp(scratch, "db build --quiet --meshes " + Quote(ycb) +
                                          " --ext obj --gripper panda --samples 120 --top 5 "
                                          "--jobs 2 --db " +
                                          db);
  INFO("stderr: " << build.err);
  REQUIRE(build.code == 0);
  const Run query = RunGrasp(scratch, "db query --db " + db);
  REQUIRE(query.code == 0);
  const json docs = json::parse(query.out);
  // the mug may get no grasp with so few draws: then it is recorded as failed
  CHECK(docs.size() >= 11);
  const Run report =
      RunGrasp(scratch, "report --quiet --db " + db + " --out " + Quote(scratch.out("report")));
  INFO("report stderr: " << report.err);
  REQUIRE(report.code == 0);
  GRASP_REQUIRE_BROWSER();
  std::vector<std::string> pages;
  for (const auto& entry : fs::directory_iterator(scratch.out("report"))) {
    if (entry.path().extension() == ".html") pages.push_back(entry.path().string());
  }
  REQUIRE(pages.size() == docs.size() + 1);
  const BrowserRun browser = CheckInBrowser(scratch, pages, "--timeout 60");
  CHECK(browser.code == 0);
  REQUIRE(browser.pages.size() == pages.size());
  // the pages by object name (the page's title is not needed: triangles identify the object)
  std::multiset<int> triangles_expected, triangles_drawn;
  for (const json& doc : docs)
    triangles_expected.insert(doc["object"]["mesh"]["triangles"].get<int>());
  for (const auto& [path, page] : browser.pages) {
    INFO(path << ": " << page["error"] << ", " << page["seconds"] << " s");
    CHECK(page["ready"] == true);
    for (const json& entry : page["console"]) CHECK(entry["level"] != "SEVERE");
    if (fs::path(path).filename() == "index.html") {
      // a row per object: the planned ones and the failed ones (with their reason)
      CHECK(IntOf(ElementById(page, "objects"), "rows") == 12);
      continue;
    }
    triangles_drawn.insert(IntOf(ElementById(page, "view-3d"), "triangles"));
    CHECK(IntOf(ElementById(page, "view-3d"), "grasps") >= 1);
    CHECK(IntOf(ElementById(page, "surface-3d"), "triangles") > 0);
    const std::vector<json> sections = ElementsOf(page, "section");
    CHECK(sections.size() == 3);
  }
  CHECK(triangles_drawn == triangles_expected);
}

TEST_CASE("grasp report: a relative mesh path is also looked up beside the plan file",
          "[apps][report]") {
  Scratch scratch;
  fs::copy_file(grasp::testing::SourceFile("data/can.obj"), scratch.in("can.obj"));
  // planned from in/ with a relative path, reported from elsewhere
  const std::string plan = "cd " + Quote(scratch.in("")) + " && " + Quote(GRASP_BINARY) +
                           " plan --quiet --mesh can.obj --samples 40 --top 3 --out plan.json";
  REQUIRE(std::system(plan.c_str()) == 0);
  REQUIRE(json::parse(ReadFile(scratch.in("plan.json")))["object"]["mesh"]["path"] == "can.obj");
  const Run run = RunGrasp(scratch, "report --quiet --plan " + Quote(scratch.in("plan.json")) +
                                        " --out " + Quote(scratch.out("report")));
  INFO("stderr: " << run.err);
  CHECK(run.code == 0);
  CHECK(fs::exists(scratch.out("report/can.html")));
}

/// Plans the can beside a wall on a table (a scene in in/, naming the shipped can); returns the
/// plan's path.
std::string WallPlan(const Scratch& scratch) {
  const std::string scene = scratch.Write(
      "wall.yaml", "object: {mesh: " + grasp::testing::SourceFile("data/can.obj") +
                       ", pose: [0, 0, 0, 1, 0, 0, 0]}\n"
                       "obstacles:\n  - {box: [0.02, 0.4, 0.3], pose: [0.048, 0, 0.15, 1, 0, 0, 0]}\n"
                       "support: {plane: [0, 0, 1, 0]}\n");
  const std::string plan = scratch.in("wall_plan.json");
  const Run run = RunGrasp(scratch, "plan --quiet --scene " + Quote(scene) +
                                        " --samples 200 --top 4 --threads 1 --out " + Quote(plan));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  return plan;
}

TEST_CASE("grasp report: a scene plan's obstacles and support drawn, in headless Chromium",
          "[apps][report][browser][scene]") {
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  const std::string plan = WallPlan(scratch);
  const json doc = json::parse(ReadFile(plan));
  const Run run = RunGrasp(
      scratch, "report --quiet --plan " + Quote(plan) + " --out " + Quote(scratch.out("report")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const std::string can = scratch.out("report/can.html");
  const BrowserRun browser = CheckInBrowser(scratch, {can});
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 0);
  REQUIRE(browser.pages.count(can) == 1);
  const json& page = browser.pages.at(can);
  INFO(page.dump());
  const int triangles = doc["object"]["mesh"]["triangles"];
  for (const char* id : {"view-3d", "view-front", "view-side", "view-top"}) {
    const json view = ElementById(page, id);
    CHECK(IntOf(view, "obstacles") == 1);
    CHECK(IntOf(view, "support") == 1);
    // the object, the wall's 12 triangles, the support's 2 and the Panda's 36
    CheckWebGlDrawn(view, triangles + 12 + 2 + 36);
  }
}

TEST_CASE("grasp report: a scene plan whose scene file is gone is one line, exit 2",
          "[apps][report][scene]") {
  Scratch scratch;
  const std::string plan = WallPlan(scratch);
  fs::remove(scratch.in("wall.yaml"));
  const Run run = RunGrasp(
      scratch, "report --quiet --plan " + Quote(plan) + " --out " + Quote(scratch.out("report")));
  grasp::apps::testing::CheckErrorLine(run, "grasp report: error: ", "wall.yaml");
  CHECK(scratch.OutFiles().empty());
}

TEST_CASE("grasp report: a URDF gripper's real meshes at the grasp's joints, in headless Chromium",
          "[apps][report][browser][urdf]") {
  GRASP_REQUIRE_SHARED(urdf, "grippers/robotiq_2f85/robotiq_2f85.urdf");
  GRASP_REQUIRE_SHARED(mug, "meshes/ycb/005_tomato_soup_can/textured.obj");
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  std::vector<std::string> pages;
  for (const char* gripper :
       {"robotiq_2f85", "franka_hand_urdf", "allegro_right", "franka_hand_mesh"}) {
    const std::string plan = scratch.in(std::string(gripper) + ".json");
    const std::string mesh =
        std::string(gripper) == "allegro_right" ? grasp::testing::SourceFile("data/can.obj") : mug;
    const Run run =
        RunGrasp(scratch, "plan --quiet --mesh " + Quote(mesh) + " --gripper " +
                              Quote(grasp::testing::SourceFile("configs/grippers/" +
                                                               std::string(gripper) + ".yaml")) +
                              " --samples 60 --top 3 --out " + Quote(plan));
    INFO(gripper << ": " << run.err);
    REQUIRE(run.code == 0);
    REQUIRE(RunGrasp(scratch, "report --quiet --plan " + Quote(plan) + " --out " +
                                  Quote(scratch.out(gripper)))
                .code == 0);
    for (const auto& entry : fs::directory_iterator(scratch.out(gripper))) {
      // the object page (not the index, not the report's .grasp-report marker)
      if (entry.path().extension() == ".html" && entry.path().filename() != "index.html")
        pages.push_back(entry.path().string());
    }
  }
  REQUIRE(pages.size() == 4);
  const BrowserRun browser = CheckInBrowser(scratch, pages, "--drag");
  REQUIRE(browser.skipped.empty());
  CHECK(browser.code == 0);
  for (const auto& [path, page] : browser.pages) {
    INFO(path << ": " << page.dump().substr(0, 3000));
    CHECK(page["ready"] == true);
    CHECK(page["console"].empty());
    // the meshes drawn: thousands of triangles (the Robotiq's and Franka's visual meshes, the
    // Allegro's, the Franka collision meshes of franka_hand_mesh.yaml), not 3 boxes
    for (const char* id : {"view-3d", "view-front", "view-side", "view-top"}) {
      CHECK(IntOf(ElementById(page, id), "gripperTriangles") > 200);
      CHECK(IntOf(ElementById(page, id), "grasps") == 1);
      CheckWebGlDrawn(ElementById(page, id), IntOf(ElementById(page, id), "triangles") +
                                                 IntOf(ElementById(page, id), "gripperTriangles"));
    }
    CHECK(IntOf(ElementById(page, "view-3d"), "draws") > 1);
  }
}

TEST_CASE("grasp bench --html: long object names do not overlap under the bars",
          "[apps][bench][browser]") {
  GRASP_REQUIRE_BROWSER();
  Scratch scratch;
  // twelve copies of the can with YCB-like names (textured.obj in numbered folders)
  for (const char* name :
       {"003_cracker_box", "004_sugar_box", "005_tomato_soup_can", "006_mustard_bottle",
        "009_gelatin_box", "010_potted_meat_can", "011_banana", "021_bleach_cleanser", "025_mug",
        "035_power_drill", "037_scissors", "048_hammer"}) {
    fs::create_directories(scratch.in(std::string("ycb/") + name));
    fs::copy_file(grasp::testing::SourceFile("data/can.obj"),
                  scratch.in(std::string("ycb/") + name + "/textured.obj"));
  }
  std::ofstream(scratch.in("a.yaml")) << "gripper: panda\nsamples: 10\ntop: 2\n";
  std::ofstream(scratch.in("b.yaml")) << "gripper: generic\nsamples: 10\ntop: 2\n";
  const Run run = RunGrasp(scratch, "bench --quiet --objects " + Quote(scratch.in("ycb")) +
                                        " --config " + Quote(scratch.in("a.yaml")) + " --config " +
                                        Quote(scratch.in("b.yaml")) + " --html " +
                                        Quote(scratch.out("bench.html")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const BrowserRun browser = CheckInBrowser(scratch, {scratch.out("bench.html")});
  REQUIRE(browser.pages.size() == 1);
  const json& page = browser.pages.begin()->second;
  CHECK(page["ready"] == true);
  int bars = 0;
  for (const json& e : page["elements"]) {
    if (!e.contains("chart") || e["chart"] != "bars") continue;
    ++bars;
    INFO(e.dump());
    CHECK(IntOf(e, "groups") == 12);
    CHECK(IntOf(e, "overlaps") == 0);
  }
  CHECK(bars >= 9);
}
