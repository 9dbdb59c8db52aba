// rinscal --batch --thermal T.json (--at-temperature C [--json P.json] [--compensation OUT]
//   | --compensation OUT [--table-step C [--from C --to C]]):
// a thermal model (rinscal-thermal/1) put to use without a log: the
// parameters and their sigma at a temperature, as a parameter set and a
// plain compensation; or the model itself for the navigation computer
// (rinscal-compensation 2, its coefficients or a table). --verify --thermal
// navigates a log with it (verify_job.cpp).

#include <cstdio>
#include <nlohmann/json.hpp>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/io/document/compensation_file.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/document/thermal_file.h"

namespace rinscal::app {
namespace {

void print_at(const ThermalModel& m, double t_c, const std::string& name) {
  std::printf("%s at %g degC (reference %g degC, fitted over %g to %g degC)\n", name.c_str(), t_c,
              m.coefficients.reference_c, m.min_c, m.max_c);
  std::printf("%-24s %13s %11s %7s\n", "parameter", "value", "sigma", "unit");
  const CalibVector value = m.at(t_c).to_vector(), sigma = m.sigma_at(t_c).to_vector();
  for (int i = 0; i < kNumCalibParams; ++i) {
    const ParamUnit& u = calib_param_units()[i];
    std::printf("%-24s %13.4f %11.4f %7s\n", calib_param_names()[i], value[i] / u.si_per_unit,
                sigma[i] / u.si_per_unit, u.unit);
  }
}

}  // namespace

int runThermal(const Options& o) {
  for (const char* input : {"log", "simulate"})
    if (o.isSet(input))
      throw Failure{kBadInput,
                    std::string("--thermal with --") + input + ": --verify navigates a log with it"};
  const bool at = o.isSet("at-temperature");
  if (!at && !o.isSet("compensation"))
    throw Failure{kBadInput, "--thermal FILE: give --at-temperature C, --compensation OUT or --verify"};
  if (at && o.isSet("table-step"))
    throw Failure{kBadInput, "--table-step goes with --compensation OUT without --at-temperature"};
  if (!at && o.isSet("json")) throw Failure{kBadInput, "--json goes with --at-temperature C"};
  for (const char* bound : {"from", "to"})
    if (o.isSet(bound) && !o.isSet("table-step"))
      throw Failure{kBadInput, std::string("--") + bound + " goes with --table-step C"};
  const bool verbose = !o.isSet("quiet");
  const std::string file = o.text("thermal");
  const ThermalModel model = load_thermal(file).model;

  if (!at) {
    std::optional<CompensationTableSpec> table;
    if (o.isSet("table-step")) {
      table = CompensationTableSpec{o.number("table-step"), model.min_c, model.max_c};
      if (o.isSet("from")) table->from_c = o.number("from");
      if (o.isSet("to")) table->to_c = o.number("to");
      compensation_table_temperatures(*table);  // a bad table fails before the file is touched
    }
    save_thermal_compensation(model, table, o.text("compensation"));
    if (verbose)
      std::printf("wrote %s: the compensation with the thermal model of %s, %s\n",
                  o.text("compensation").c_str(), file.c_str(),
                  table ? ("a table of " + std::to_string(compensation_table_temperatures(*table).size()) +
                           " temperatures")
                              .c_str()
                        : "its coefficients");
    return kAccepted;
  }

  const double t_c = o.number("at-temperature");
  if (!(t_c >= kMinTemperatureC && t_c <= kMaxTemperatureC))
    throw Failure{kBadInput,
                  "--at-temperature: " + o.text("at-temperature") + " degC is beyond -100..200 degC"};
  if (t_c < model.min_c || t_c > model.max_c)
    std::fprintf(stderr,
                 "rinscal: warning: %g degC is beyond the thermal model's range (%g to %g degC): the model"
                 " extrapolates\n",
                 t_c, model.min_c, model.max_c);
  if (verbose) print_at(model, t_c, file);
  if (o.isSet("json")) {
    // A parameter set like a calibration's, with where it came from beside it.
    nlohmann::ordered_json j =
        nlohmann::ordered_json::parse(params_to_json({model.at(t_c), model.sigma_at(t_c)}));
    j["temperature_c"] = t_c;
    j["thermal_model"] = file;
    write_text(j.dump(2) + "\n", o.text("json"));
    if (verbose) std::printf("wrote %s\n", o.text("json").c_str());
  }
  if (o.isSet("compensation")) {
    save_compensation(model.at(t_c), o.text("compensation"));
    if (verbose) std::printf("wrote %s\n", o.text("compensation").c_str());
  }
  return kAccepted;
}

}  // namespace rinscal::app
