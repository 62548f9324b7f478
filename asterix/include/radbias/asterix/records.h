// The decoded content of ASTERIX records: CAT048 monoradar target reports,
// CAT034 monoradar service messages, CAT021 ADS-B target reports and CAT063
// sensor status messages (EUROCONTROL UAPs, CAT048 edition 1.2x, CAT034
// edition 1.2x, CAT021 edition 2.x, CAT063 edition 1.6). Values are in the units of the standard,
// named in each field; every LSB is a power of two or a small multiple of one (6.25 ft, 25 ft, 1
// kt), so these doubles hold the transmitted values exactly (Mach in I021/150, LSB 0.001,
// excepted).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace radbias::asterix {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// I048/010, I034/010: the radar; radbias names it SAC << 8 | SIC.
struct DataSource {
  std::uint8_t sac = 0;  // system area code
  std::uint8_t sic = 0;  // system identification code
  std::uint16_t radar_id() const { return static_cast<std::uint16_t>(sac << 8 | sic); }
};

// I048/020: how the plot was detected. Only the first two octets are kept;
// later extents are skipped.
struct TargetReportDescriptor {
  std::uint8_t typ = 0;      // 0 none, 1 PSR, 2 SSR, 3 SSR+PSR, 4 Mode S all-call, 5 roll-call, ...
  bool simulated = false;    // SIM
  bool rdp_chain_2 = false;  // RDP
  bool spi = false;          // special position identification
  bool fixed_transponder = false;   // RAB: report from a field monitor
  bool has_first_extent = false;    // the octet below was present
  bool test_target = false;         // TST
  bool extended_range = false;      // ERR
  bool x_pulse = false;             // XPP
  bool military_emergency = false;  // ME
  bool military_id = false;         // MI
  std::uint8_t foe_fri = 0;         // FOE/FRI, 2 bits
};

// I048/040: measured slant range and azimuth.
struct MeasuredPolar {
  double rho_nm = 0.0;     // slant range, NM, LSB 1/256 NM
  double theta_deg = 0.0;  // azimuth clockwise from north, degrees in [0, 360), LSB 360/2^16
};

// I048/070: Mode 3/A code.
struct Mode3A {
  std::uint16_t code = 0;      // 12 bits; printed in octal it is the squawk (e.g. 07000)
  bool not_validated = false;  // V
  bool garbled = false;        // G
  bool smoothed = false;       // L: not from the last reply
};

// I048/090: Mode C flight level.
struct FlightLevel {
  double flight_level = 0.0;   // FL (hundreds of feet), LSB 1/4, may be negative
  bool not_validated = false;  // V
  bool garbled = false;        // G
};

// I048/130: radar plot characteristics; each subfield optional.
struct PlotCharacteristics {
  std::optional<double> ssr_runlength_deg;       // SRL, LSB 360/2^13
  std::optional<int> ssr_replies;                // SRR
  std::optional<int> ssr_amplitude_dbm;          // SAM, signed
  std::optional<double> psr_runlength_deg;       // PRL, LSB 360/2^13
  std::optional<int> psr_amplitude_dbm;          // PAM, signed
  std::optional<double> range_difference_nm;     // RPD, signed, LSB 1/256 NM
  std::optional<double> azimuth_difference_deg;  // APD, signed, LSB 360/2^14
};

// I048/170: track status, first two octets.
struct TrackStatus {
  bool tentative = false;       // CNF
  std::uint8_t rad = 0;         // sensor: 0 combined, 1 PSR, 2 SSR/Mode S, 3 invalid
  bool doubtful = false;        // DOU
  bool manoeuvre = false;       // MAH
  std::uint8_t climb_mode = 0;  // CDM: 0 maintaining, 1 climbing, 2 descending, 3 unknown
  bool has_first_extent = false;
  bool end_of_track = false;         // TRE
  bool ghost = false;                // GHO
  bool neighbour_supported = false;  // SUP
  bool slant_corrected = false;      // TCC
};

// I048/200: calculated track velocity.
struct TrackVelocity {
  double ground_speed_nm_s = 0.0;  // LSB 2^-14 NM/s
  double heading_deg = 0.0;        // LSB 360/2^16
};

// One CAT048 target report. An item the record did not carry is empty.
struct Cat048Report {
  std::optional<DataSource> source;                  // I048/010
  std::optional<double> time_of_day_s;               // I048/140, s since midnight UTC, LSB 1/128 s
  std::optional<TargetReportDescriptor> descriptor;  // I048/020
  std::optional<MeasuredPolar> position;             // I048/040
  std::optional<Mode3A> mode_3a;                     // I048/070
  std::optional<FlightLevel> flight_level;           // I048/090
  std::optional<double> height_3d_ft;                // I048/110, LSB 25 ft, signed
  std::optional<PlotCharacteristics> characteristics;  // I048/130
  std::optional<std::uint16_t> track_number;           // I048/161, 12 bits
  std::optional<TrackStatus> track_status;             // I048/170
  std::optional<TrackVelocity> velocity;               // I048/200
  std::optional<std::uint32_t> aircraft_address;       // I048/220, 24-bit Mode S address
  std::optional<std::string> aircraft_id;  // I048/240, 8 characters, trailing spaces kept
  // time_of_day_s placed on the reference's day (time_of_day.h): UTC seconds
  // since the Unix epoch; NaN without I048/140.
  double time_utc_s = kNaN;
};

// I034/000 message types.
enum class Cat034MessageType : std::uint8_t {
  kNorthMarker = 1,
  kSectorCrossing = 2,
  kGeographicalFiltering = 3,
  kJammingStrobe = 4,
};

// I034/050 system configuration and status (each subfield optional, raw).
struct SystemConfiguration {
  std::optional<std::uint8_t> com;
  std::optional<std::uint8_t> psr;
  std::optional<std::uint8_t> ssr;
  std::optional<std::uint16_t> mds;
};

// I034/060 system processing mode (each subfield optional, raw).
struct ProcessingMode {
  std::optional<std::uint8_t> com;
  std::optional<std::uint8_t> psr;
  std::optional<std::uint8_t> ssr;
  std::optional<std::uint8_t> mds;
};

// I034/120: the radar's 3D position, WGS-84.
struct SourcePosition {
  double height_m = 0.0;       // HGT, above the WGS-84 ellipsoid, LSB 1 m, two's complement
  double latitude_deg = 0.0;   // LAT, LSB 180/2^23, two's complement
  double longitude_deg = 0.0;  // LON, LSB 180/2^23, two's complement
};

// One CAT034 service message.
struct Cat034Message {
  std::optional<DataSource> source;                  // I034/010
  std::optional<std::uint8_t> message_type;          // I034/000 (Cat034MessageType)
  std::optional<double> time_of_day_s;               // I034/030, LSB 1/128 s
  std::optional<double> sector_azimuth_deg;          // I034/020, LSB 360/2^8
  std::optional<double> antenna_rotation_period_s;   // I034/041, LSB 1/128 s
  std::optional<SystemConfiguration> configuration;  // I034/050
  std::optional<ProcessingMode> processing_mode;     // I034/060
  std::optional<SourcePosition> position;            // I034/120
  double time_utc_s = kNaN;                          // as Cat048Report::time_utc_s
};

// I021/040: the target report descriptor. The first octet and the first
// extent are kept; later extents are skipped.
struct AdsbDescriptor {
  // ATP: 0 24-bit ICAO address, 1 duplicate address, 2 surface vehicle
  // address, 3 anonymous address, 4-7 reserved.
  std::uint8_t address_type = 0;
  std::uint8_t altitude_reporting = 0;   // ARC: 0 25 ft, 1 100 ft, 2 unknown, 3 invalid
  bool range_check = false;              // RC: range check passed, CPR validation pending
  bool fixed_transponder = false;        // RAB: report from a field monitor
  bool has_first_extent = false;         // the flags below were present
  bool differential_correction = false;  // DCR
  bool ground = false;                   // GBS: ground bit set
  bool simulated = false;                // SIM
  bool test_target = false;              // TST
  bool no_selected_altitude = false;     // SAA: equipment not capable of selected altitude
  std::uint8_t confidence_level = 0;     // CL: 0 valid, 1 suspect, 2 no information
};

// I021/090: the quality indicators the aircraft transmits (per its MOPS
// version, I021/210). The extents' values are empty when the extent was not
// sent.
struct AdsbQuality {
  std::uint8_t nucr_nacv = 0;                  // NUCr or NACv, 3 bits
  std::uint8_t nucp_nic = 0;                   // NUCp (MOPS version 0) or NIC, 4 bits
  std::optional<std::uint8_t> nic_baro;        // first extent: NIC for barometric altitude
  std::optional<std::uint8_t> sil;             // SIL, 2 bits
  std::optional<std::uint8_t> nacp;            // NACp, 4 bits
  std::optional<std::uint8_t> sil_supplement;  // second extent: SIL supplement
  std::optional<std::uint8_t> sda;             // SDA, 2 bits
  std::optional<std::uint8_t> gva;             // GVA, 2 bits
  std::optional<std::uint8_t> pic;             // third extent: PIC, 4 bits
};

// I021/210: MOPS version.
struct MopsVersion {
  bool not_supported = false;  // VNS
  std::uint8_t version = 0;    // VN: 0 DO-260, 1 DO-260A, 2 DO-260B, 3 DO-260C
  std::uint8_t link = 0;       // LTT: 0 other, 1 UAT, 2 1090 ES, 3 VDL 4
};

// WGS-84 latitude and longitude, degrees (I021/130: LSB 180/2^23, I021/131:
// LSB 180/2^30; both two's complement).
struct Wgs84Position {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
};

// I021/150: air speed, IAS or Mach.
struct AirSpeed {
  bool mach = false;   // IM: the value is Mach (LSB 0.001), else IAS (LSB 2^-14 NM/s)
  double value = 0.0;  // NM/s or Mach
};

// I021/151: true airspeed.
struct TrueAirspeed {
  bool range_exceeded = false;  // RE: the true value is above this one
  double speed_kt = 0.0;        // LSB 1 kt
};

// I021/155 and I021/157: a vertical rate, two's complement.
struct VerticalRate {
  bool range_exceeded = false;  // RE: the true value is beyond this one
  double rate_ft_min = 0.0;     // LSB 6.25 ft/min, up positive
};

// I021/160: airborne ground vector.
struct GroundVector {
  bool range_exceeded = false;     // RE: the true speed is above this one
  double ground_speed_nm_s = 0.0;  // LSB 2^-14 NM/s
  double track_angle_deg = 0.0;    // clockwise from true north, LSB 360/2^16, in [0, 360)
};

// The CAT021 editions the decoder reads. Their UAPs differ and a record
// does not say its edition, so the reader is told (asterix/README.md,
// "Editions"): k2, the UAP of edition 2.1 and later (2.1 ... 2.6, the
// default), and k0_23, edition 0.23 of old ADS-B ground stations (I021/030
// its only time, I021/090 a figure of merit with NUCp).
enum class Cat021Edition : std::uint8_t { k2, k0_23 };

// One CAT021 ADS-B target report. An item the record did not carry is empty.
// Edition 0.23's items are read into the fields of their 2.x namesakes in
// 2.x's codes and units (asterix/README.md, "Editions").
struct Cat021Report {
  Cat021Edition edition = Cat021Edition::k2;  // the UAP it was read (or is written) with
  std::optional<DataSource> source;           // I021/010: the ground station
  std::optional<AdsbDescriptor> descriptor;   // I021/040
  std::optional<std::uint16_t> track_number;  // I021/161, 12 bits
  // Times of day, s since midnight UTC, LSB 1/128 s:
  std::optional<double> time_of_applicability_position_s;  // I021/071
  std::optional<double> time_of_applicability_velocity_s;  // I021/072
  std::optional<double> time_of_reception_position_s;      // I021/073
  std::optional<double> time_of_reception_velocity_s;      // I021/075
  std::optional<double> time_of_transmission_s;            // I021/077
  std::optional<Wgs84Position> position;                   // I021/130
  std::optional<Wgs84Position> position_high_resolution;   // I021/131
  std::optional<AirSpeed> air_speed;                       // I021/150
  std::optional<TrueAirspeed> true_airspeed;               // I021/151
  std::optional<std::uint32_t> target_address;             // I021/080, 24 bits
  // I021/140: above the WGS-84 ellipsoid (the standard: from a plane
  // tangent to it), LSB 6.25 ft, two's complement; 204793.75 ft (0x7fff)
  // means "greater than".
  std::optional<double> geometric_height_ft;
  std::optional<AdsbQuality> quality;                    // I021/090
  std::optional<MopsVersion> mops_version;               // I021/210
  std::optional<double> flight_level;                    // I021/145, LSB 1/4 FL, two's complement
  std::optional<double> magnetic_heading_deg;            // I021/152, LSB 360/2^16
  std::optional<VerticalRate> barometric_vertical_rate;  // I021/155
  std::optional<VerticalRate> geometric_vertical_rate;   // I021/157
  std::optional<GroundVector> ground_vector;             // I021/160
  std::optional<std::string> target_id;  // I021/170, 8 characters, trailing spaces kept
  // The position's time placed on the reference's day (time_of_day.h): UTC
  // seconds since the Unix epoch of I021/071, else of I021/073; NaN without
  // either.
  double time_utc_s = kNaN;
};

// I063/060 CON: the sensor's connection status.
enum class SensorConnection : std::uint8_t {
  kOperational = 0,
  kDegraded = 1,
  kInitialization = 2,
  kNotConnected = 3,
};

// I063/060: sensor configuration and status. The first octet always, the
// first extent when has_first_extent; NOGO bits set mean "not going".
struct SensorStatus {
  std::uint8_t connection = 0;  // CON (SensorConnection), 2 bits
  bool psr_nogo = false;        // PSR
  bool ssr_nogo = false;        // SSR
  bool mds_nogo = false;        // MDS
  bool ads_nogo = false;        // ADS
  bool mlt_nogo = false;        // MLT
  bool has_first_extent = false;
  bool operational_release = false;      // OPS: 1 inoperable or unknown
  bool processor_overload = false;       // ODP
  bool transmission_overload = false;    // OXT
  bool monitoring_disconnected = false;  // MSC
  bool time_source_invalid = false;      // TSV
  bool no_plot_warning = false;          // NPW
};

// I063/080 and I063/090: range gain and bias of one channel.
struct RangeGainBias {
  double gain = 0.0;     // SRG / PRG, LSB 1e-5, two's complement
  double bias_nm = 0.0;  // SRB / PRB, LSB 1/128 NM, two's complement
};

// One CAT063 sensor status message: what a tracker says of one sensor.
struct Cat063Message {
  std::optional<DataSource> source;              // I063/010: the tracker (SDPS) sending it
  std::optional<std::uint8_t> service_id;        // I063/015
  std::optional<double> time_of_day_s;           // I063/030, time of message, LSB 1/128 s
  std::optional<DataSource> sensor;              // I063/050: the sensor it is about
  std::optional<SensorStatus> status;            // I063/060
  std::optional<double> time_stamping_bias_ms;   // I063/070, LSB 1 ms, two's complement
  std::optional<RangeGainBias> ssr_range;        // I063/080: SSR / Mode S
  std::optional<double> ssr_azimuth_bias_deg;    // I063/081, LSB 360/2^16, two's complement
  std::optional<RangeGainBias> psr_range;        // I063/090
  std::optional<double> psr_azimuth_bias_deg;    // I063/091, LSB 360/2^16, two's complement
  std::optional<double> psr_elevation_bias_deg;  // I063/092, LSB 360/2^16, two's complement
  double time_utc_s = kNaN;                      // as Cat048Report::time_utc_s, of I063/030
};

}  // namespace radbias::asterix
