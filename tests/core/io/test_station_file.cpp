#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/io/document/station_file.h"

using namespace rinscal;

namespace {

const char* kStation = R"({
  "format": "rinscal-station/1",
  "comment": "bay 3",
  "gimbal": {"make": "Acutronic", "model": "AC2247", "serial": "T-0815"},
  "encoder_resolution_arcsec": 0.36,
  "certificate": {"number": "DKD-K-12345", "issued": "2026-01-15", "due": "2027-01-14"}
})";

// kStation with `from` replaced by `to`: one field wrong at a time.
std::string with(const std::string& from, const std::string& to) {
  std::string s = kStation;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    station_from_json(text);
  } catch (const StationError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(StationFile, ReadsEveryFieldAndWritesItBack) {
  const StationRecord s = station_from_json(kStation);
  EXPECT_EQ(s.gimbal.make, "Acutronic");
  EXPECT_EQ(s.gimbal.model, "AC2247");
  EXPECT_EQ(s.gimbal.serial, "T-0815");
  EXPECT_EQ(s.encoder_resolution_arcsec, 0.36);
  EXPECT_EQ(s.certificate.number, "DKD-K-12345");
  EXPECT_EQ(s.certificate.issued, "2026-01-15");
  EXPECT_EQ(s.certificate.due, "2027-01-14");
  EXPECT_TRUE(station_from_json(station_to_json(s)) == s);
}

TEST(StationFile, ErrorsNameTheField) {
  EXPECT_EQ(error_of(with("\"2027-01-14\"", "\"14.01.2027\"")), "certificate.due: not a date (YYYY-MM-DD)");
  EXPECT_EQ(error_of(with("\"2026-01-15\"", "\"2026-02-29\"")),
            "certificate.issued: not a date (YYYY-MM-DD)");  // 2026 is not a leap year
  EXPECT_EQ(error_of(with("\"2026-01-15\"", "\"2027-02-01\"")),
            "certificate.due: 2027-01-14 is before its issue date 2027-02-01");
  EXPECT_EQ(error_of(with("0.36", "0")), "encoder_resolution_arcsec: expected a number > 0 (arcsec)");
  EXPECT_EQ(error_of(with("\"serial\": \"T-0815\"", "\"serail\": \"T-0815\"")),
            "gimbal.serail: unknown field (expected make, model, serial)");
  EXPECT_EQ(error_of(with("\"make\": \"Acutronic\", ", "")), "gimbal.make: missing");
  EXPECT_EQ(error_of(with("rinscal-station/1", "rinscal-station/2")),
            "format: expected \"rinscal-station/1\"");
  EXPECT_EQ(
      error_of(with("\"comment\"", "\"bay\"")),
      "bay: unknown field (expected format, comment, gimbal, encoder_resolution_arcsec or certificate)");
}

TEST(StationFile, LoadNamesTheFile) {
  const std::string name = testing::TempDir() + "station.json";
  std::ofstream(name) << with("\"2027-01-14\"", "\"soon\"");
  try {
    load_station(name);
    FAIL() << "accepted";
  } catch (const StationError& e) {
    EXPECT_EQ(std::string(e.what()), name + ": certificate.due: not a date (YYYY-MM-DD)");
  }
}

TEST(StationFile, CalendarDates) {
  EXPECT_TRUE(is_iso_date("2024-02-29"));
  EXPECT_TRUE(is_iso_date("2000-02-29"));
  EXPECT_FALSE(is_iso_date("1900-02-29"));
  EXPECT_FALSE(is_iso_date("2026-04-31"));
  EXPECT_FALSE(is_iso_date("2026-13-01"));
  EXPECT_FALSE(is_iso_date("2026-1-01"));
  EXPECT_TRUE(is_iso_date("2026-12-31"));
}

TEST(StationFile, CertificateStateOnADate) {
  const StationRecord s = station_from_json(kStation);
  EXPECT_EQ(certificate_state(s, "2026-01-15"), CertificateState::Valid);  // both ends included
  EXPECT_EQ(certificate_state(s, "2027-01-14"), CertificateState::Valid);
  EXPECT_EQ(certificate_state(s, "2027-01-15"), CertificateState::Overdue);
  EXPECT_EQ(certificate_state(s, "2026-01-14"), CertificateState::NotYetIssued);
  EXPECT_EQ(certificate_state_text(s, "2027-03-01"), "overdue on 2027-03-01 (due 2027-01-14)");
}

// An overdue certificate is flagged; only the limits' option makes it reject.
TEST(StationFile, OverdueCertificateIsFlaggedAndRejectsOnlyWhenTheLimitsSaySo) {
  const StationRecord s = station_from_json(kStation);
  AcceptanceLimits limits = default_limits();
  EXPECT_FALSE(limits.reject_overdue_certificate);
  AcceptanceResult flagged;
  judge_certificate(flagged, limits, s, "2027-03-01");
  EXPECT_TRUE(flagged.certificate.judged);
  EXPECT_EQ(flagged.certificate.state, CertificateState::Overdue);
  EXPECT_FALSE(flagged.certificate.rejects);
  EXPECT_TRUE(flagged.passed);
  EXPECT_EQ(flagged.certificate.reason,
            "certificate DKD-K-12345 overdue on 2027-03-01 (due 2027-01-14): flagged, not rejected"
            " (reject_overdue_certificate is false)");

  limits = limits_from_json(R"({"format": "rinscal-limits/1", "reject_overdue_certificate": true})");
  AcceptanceResult rejected;
  judge_certificate(rejected, limits, s, "2027-03-01");
  EXPECT_TRUE(rejected.certificate.rejects);
  EXPECT_FALSE(rejected.passed);

  AcceptanceResult valid;
  judge_certificate(valid, limits, s, "2026-12-24");
  EXPECT_TRUE(valid.passed);
  EXPECT_EQ(valid.certificate.reason, "certificate DKD-K-12345 valid on 2026-12-24 (due 2027-01-14)");

  // The verdict document carries it, and a stored one gives it back.
  const StoredAcceptance stored = acceptance_from_json(acceptance_to_json(rejected, "lab", NoiseReport{}));
  ASSERT_TRUE(stored.certificate);
  EXPECT_EQ(stored.certificate->state, CertificateState::Overdue);
  EXPECT_TRUE(stored.certificate->rejects);
  EXPECT_EQ(stored.certificate->reason, rejected.certificate.reason);
  EXPECT_EQ(stored.certificate->due, "2027-01-14");
  EXPECT_EQ(stored.certificate->session_date, "2027-03-01");
  // Without a station record the document is as before.
  EXPECT_FALSE(
      acceptance_from_json(acceptance_to_json(AcceptanceResult{}, "lab", NoiseReport{})).certificate);

  EXPECT_THROW(limits_from_json(R"({"format": "rinscal-limits/1", "reject_overdue_certificate": 1})"),
               LimitsError);
}
