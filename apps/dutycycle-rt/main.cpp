#include "dutycycle_apps/tool_runner.hpp"
#include "dutycycle_apps/tools.hpp"

int main(int argc, char** argv) {
  return dutycycle::tool_main("dutycycle-rt", dutycycle::apps::dutycycle_rt, argc, argv);
}
