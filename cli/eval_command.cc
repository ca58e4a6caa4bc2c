// classmate eval <relations | ate | map | rgbd | camera> ...: scores of the engine's output
// against ground truth (docs/evaluation.md). The last line on stdout is JSON.

#include <cstring>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/eval_commands.h"

namespace classmate::cli {

bool ParseFrame(const char* value, bool* at_start) {
  const std::string v = value;
  if (v != "start" && v != "world") return false;
  *at_start = v == "start";
  return true;
}

int RunEval(int argc, char** argv) {
  const std::string sub = argc >= 2 ? argv[1] : "";
  if (sub == "relations") return RunEvalRelations(argc - 1, argv + 1);
  if (sub == "ate") return RunEvalAte(argc - 1, argv + 1);
  if (sub == "map") return RunEvalMap(argc - 1, argv + 1);
  if (sub == "rgbd") return RunEvalRgbd(argc - 1, argv + 1);
  if (sub == "camera") return RunEvalCamera(argc - 1, argv + 1);
  std::ostream& out = sub == "--help" || sub == "-h" ? std::cout : std::cerr;
  out << "usage: classmate eval relations --trajectory T.txt --relations FILE.relations\n"
         "       classmate eval ate --trajectory T.txt (--session S.cms | --reference R.txt) [--frame start|world]\n"
         "       classmate eval map --map M.yaml (--world W.yaml | --session S.cms) [--laser-height H]\n"
         "                          [--frame start|world]\n"
         "       classmate eval rgbd --dataset DIR|S.cms [--intrinsics fx,fy,cx,cy] [--depth-scale S] [--list]\n"
         "       classmate eval camera --session S.cms [--world W.yaml]\n"
         "`classmate eval <subcommand> --help` describes one; docs/evaluation.md defines the metrics.\n";
  return sub == "--help" || sub == "-h" ? 0 : 2;
}

}  // namespace classmate::cli
