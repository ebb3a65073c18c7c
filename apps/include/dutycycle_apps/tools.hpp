#pragma once
// Every tool as a function: arguments without argv[0], and the three streams.
#include <iosfwd>
#include <string>
#include <vector>

namespace dutycycle::apps {

/// soil-sinkage: contact and hub-torque terms of one wheel (see `soil-sinkage --help`).
int soil_sinkage(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                 std::ostream& err);

/// axle-kin: linkage kinematics and statics over the stroke (see `axle-kin --help`).
int axle_kin(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

/// dutycycle-gen: duty cycles from a steering manoeuvre (see `dutycycle-gen --help`).
int dutycycle_gen(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                  std::ostream& err);

/// lut-export: the DAQ's look-up tables from a duty cycle (see `lut-export --help`).
int lut_export(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

/// dutycycle-rt: the co-simulation UDP server (see `dutycycle-rt --help`).
int dutycycle_rt(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                 std::ostream& err);

}  // namespace dutycycle::apps
