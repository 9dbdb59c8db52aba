#include "rinscal/io/document/station_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "rinscal/io/document/document_file.h"

namespace rinscal {
namespace {

using json = nlohmann::ordered_json;  // errors follow the file's order, and the output reads in a fixed one

constexpr const char* kFormat = "rinscal-station/1";

// The object at key of j: every field of `known` required, no other ("comment" aside).
const json& object_member(const json& j, const std::string& key, std::initializer_list<const char*> known) {
  const auto it = j.find(key);
  if (it == j.end()) throw StationError(key + ": missing");
  if (!it->is_object()) throw StationError(key + ": expected an object");
  for (const auto& [field, value] : it->items()) {
    bool ok = field == "comment";
    for (const char* k : known) ok = ok || field == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
      throw StationError(key + "." + field + ": unknown field (expected " + list + ")");
    }
  }
  return *it;
}

std::string text_member(const json& j, const std::string& where, const char* key) {
  const auto it = j.find(key);
  const std::string name = where + "." + key;
  if (it == j.end()) throw StationError(name + ": missing");
  if (!it->is_string() || it->get<std::string>().empty()) throw StationError(name + ": expected a text");
  return it->get<std::string>();
}

std::string date_member(const json& j, const std::string& where, const char* key) {
  const std::string text = text_member(j, where, key);
  if (!is_iso_date(text)) throw StationError(where + "." + key + ": not a date (YYYY-MM-DD)");
  return text;
}

}  // namespace

bool StationRecord::operator==(const StationRecord& o) const {
  return gimbal.make == o.gimbal.make && gimbal.model == o.gimbal.model && gimbal.serial == o.gimbal.serial &&
         encoder_resolution_arcsec == o.encoder_resolution_arcsec &&
         certificate.number == o.certificate.number && certificate.issued == o.certificate.issued &&
         certificate.due == o.certificate.due;
}

bool is_iso_date(const std::string& s) {
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') return false;
  for (const int i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (s[i] < '0' || s[i] > '9') return false;
  const int year = std::stoi(s.substr(0, 4)), month = std::stoi(s.substr(5, 2)),
            day = std::stoi(s.substr(8, 2));
  if (month < 1 || month > 12 || day < 1) return false;
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return day <= kDays[month - 1] + (month == 2 && leap ? 1 : 0);
}

StationRecord station_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw StationError(std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object()) throw StationError("expected a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    throw StationError(std::string("format: expected \"") + kFormat + "\"");
  for (const auto& [key, value] : j.items())
    if (key != "format" && key != "comment" && key != "gimbal" && key != "encoder_resolution_arcsec" &&
        key != "certificate")
      throw StationError(key +
                         ": unknown field (expected format, comment, gimbal, encoder_resolution_arcsec or"
                         " certificate)");
  StationRecord s;
  const json& gimbal = object_member(j, "gimbal", {"make", "model", "serial"});
  s.gimbal = {text_member(gimbal, "gimbal", "make"), text_member(gimbal, "gimbal", "model"),
              text_member(gimbal, "gimbal", "serial")};
  const auto resolution = j.find("encoder_resolution_arcsec");
  if (resolution == j.end()) throw StationError("encoder_resolution_arcsec: missing");
  if (!resolution->is_number() || !std::isfinite(resolution->get<double>()) ||
      !(resolution->get<double>() > 0.0))
    throw StationError("encoder_resolution_arcsec: expected a number > 0 (arcsec)");
  s.encoder_resolution_arcsec = resolution->get<double>();
  const json& certificate = object_member(j, "certificate", {"number", "issued", "due"});
  s.certificate = {text_member(certificate, "certificate", "number"),
                   date_member(certificate, "certificate", "issued"),
                   date_member(certificate, "certificate", "due")};
  if (s.certificate.due < s.certificate.issued)
    throw StationError("certificate.due: " + s.certificate.due + " is before its issue date " +
                       s.certificate.issued);
  return s;
}

StationRecord load_station(const std::string& filename) {
  return load_document<StationError>(filename, station_from_json);
}

std::string station_to_json(const StationRecord& s) {
  const json j = {
      {"format", kFormat},
      {"gimbal", {{"make", s.gimbal.make}, {"model", s.gimbal.model}, {"serial", s.gimbal.serial}}},
      {"encoder_resolution_arcsec", s.encoder_resolution_arcsec},
      {"certificate",
       {{"number", s.certificate.number}, {"issued", s.certificate.issued}, {"due", s.certificate.due}}}};
  return j.dump(2) + "\n";
}

CertificateState certificate_state(const StationRecord& s, const std::string& date) {
  if (date > s.certificate.due) return CertificateState::Overdue;
  if (date < s.certificate.issued) return CertificateState::NotYetIssued;
  return CertificateState::Valid;
}

std::string certificate_state_text(const StationRecord& s, const std::string& date) {
  switch (certificate_state(s, date)) {
    case CertificateState::Overdue:
      return "overdue on " + date + " (due " + s.certificate.due + ")";
    case CertificateState::NotYetIssued:
      return "not yet issued on " + date + " (issued " + s.certificate.issued + ")";
    case CertificateState::Valid:
      break;
  }
  return "valid on " + date + " (due " + s.certificate.due + ")";
}

}  // namespace rinscal
