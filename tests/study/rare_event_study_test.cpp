// ahtsim's model as an OpenTURNS limit state (study/rare_event_study.h): the study file's
// method and [event] (errors name file, field and value), the event's margins against the
// thresholds of SPEC §7 and the torque limits of SPEC §5.3, and an estimate interrupted and
// run again re-simulates nothing (its evaluations are in the store, keyed by input point).
#include "ahtsim/study/rare_event_study.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ahtsim/error.h"
#include "ahtsim/io/model_file.h"
#include "ahtsim/io/study_file.h"
#include "ahtsim/report/rare_event_report.h"
#include "ahtsim/study/study_summary.h"
#include "support/temp_dir_test.h"
#include "support/error_of.h"

namespace ahtsim::study {
namespace {

// A short study (0.3-s shakes: a trial takes milliseconds) with a rare-event method.
std::string rare_study(const std::string& method, const std::string& event, int trials = 16) {
  return "format = \"ahtsim-study/1\"\nname = \"rare test\"\nmodel = \"infant-4.5mo\"\ntrials = " + std::to_string(trials) +
         "\nseed = 7\nage = \"4.5mo\"\nmethod = \"" + method + "\"\n[solver]\nengine = \"chain\"\naccuracy = 1e-5\n"
         "duration_s = 0.3\n[event]\n" + event +
         "\n[[random]]\nname = \"shake.frequency_hz\"\ndistribution = \"lognormal\"\nmean = 2.0\nsd = 0.5\n"
         "[[random]]\nname = \"head_mass\"\ndistribution = \"normal\"\n";
}

std::string error_of(const std::string& text) {
  return ahtsim::testing::error_of([&] { io::parse_study(text, "s.toml"); });
}

injury::InjuryThresholds thresholds_4_5mo() { return injury::scale_thresholds(*injury::brain_mass_for_age("4.5mo")); }

TEST(RareEventStudyFile, ParsesMethodEventAndOptions) {
  const Study s = io::parse_study(rare_study("subset", "output = \"peak_angular_velocity_rad_per_s\"\nthreshold = \"sdh\"\nfilter = true\n"
                                                       "[method_options]\nbatch_size = 8\nlevel_probability = 0.2\nmax_levels = 6"), "s.toml");
  ASSERT_TRUE(s.rare_event);
  EXPECT_EQ(s.rare_event->options.method, RareEventMethod::kSubset);
  EXPECT_EQ(s.rare_event->options.batch_size, 8);
  EXPECT_EQ(s.rare_event->options.level_probability, 0.2);
  EXPECT_EQ(s.rare_event->options.max_levels, 6);
  EXPECT_FALSE(s.rare_event->options.proposal_range);
  const Study w = io::parse_study(rare_study("subset", "region = \"sdh\"\n[method_options]\nproposal_range = 1.0"), "s.toml");
  EXPECT_EQ(*w.rare_event->options.proposal_range, 1.0);
  EXPECT_NE(error_of(rare_study("subset", "region = \"sdh\"\n[method_options]\nproposal_range = 0.0")).find("proposal_range: must lie in (0, 10], not 0.0"),
            std::string::npos);
  EXPECT_NE(error_of(rare_study("form", "region = \"sdh\"\n[method_options]\nproposal_range = 1.0")).find("proposal_range: is used by subset only"),
            std::string::npos);
  EXPECT_EQ(s.rare_event->event.threshold_name, "sdh");
  EXPECT_TRUE(s.rare_event->event.filter);
  const Study n = io::parse_study(rare_study("form", "output = \"peak_linear_acceleration_mps2\"\nthreshold = 400.0"), "s.toml");
  EXPECT_EQ(*n.rare_event->event.threshold_value, 400.0);
}

TEST(RareEventStudyFile, ErrorsNameTheFileFieldAndValue) {
  EXPECT_NE(error_of(rare_study("montecarlo", "region = \"sdh\"")).find("s.toml"), std::string::npos);
  EXPECT_NE(error_of(rare_study("montecarlo", "region = \"sdh\"")).find("method \"montecarlo\" is not one of crude, lhs, sobol-sequence, subset, form, sorm, importance, nais"),
            std::string::npos);
  EXPECT_NE(error_of(rare_study("crude", "region = \"dai\"")).find("region"), std::string::npos);
  EXPECT_NE(error_of(rare_study("crude", "region = \"dai\"")).find("\"dai\" is not sdh or concussion"), std::string::npos);
  EXPECT_NE(error_of(rare_study("crude", "output = \"peak_angular_velocity_rad_per_s\"\nthreshold = -3.0")).find("threshold"),
            std::string::npos);
  EXPECT_NE(error_of(rare_study("crude", "output = \"peak_angular_velocity_rad_per_s\"")).find("threshold"), std::string::npos);
  EXPECT_NE(error_of(rare_study("crude", "region = \"sdh\"\noutput = \"peak_angular_velocity_rad_per_s\"")).find("exactly one"),
            std::string::npos);
  EXPECT_NE(error_of(rare_study("crude", "region = \"sdh\"\n[method_options]\ngradient_step_sd = 0")).find("gradient_step_sd"),
            std::string::npos);
  EXPECT_NE(error_of(rare_study("subset", "region = \"sdh\"\n[method_options]\nmax_levels = 1")).find("max_levels: must be a whole number in [2, 100], not 1"),
            std::string::npos);
  // NAIS takes normal variables only (the design's lognormal frequency is bounded below).
  EXPECT_NE(error_of(rare_study("nais", "region = \"sdh\"")).find("s.toml"), std::string::npos);
  EXPECT_NE(error_of(rare_study("nais", "region = \"sdh\"")).find("'shake.frequency_hz' is lognormal: use subset or importance"),
            std::string::npos)
      << error_of(rare_study("nais", "region = \"sdh\""));
  // [event] without a method.
  std::string no_method = rare_study("crude", "region = \"sdh\"");
  no_method.replace(no_method.find("method = \"crude\"\n"), 17, "");
  EXPECT_NE(error_of(no_method).find("event"), std::string::npos);
  EXPECT_NE(error_of(no_method).find("needs method"), std::string::npos);
}

// design_point_start: by variable name, unnamed variables at their mean (NaN), each value
// inside its variable's support, for the methods with a design-point search only.
TEST(RareEventStudyFile, DesignPointStartIsReadByNameAndChecked) {
  const std::string event = "region = \"sdh\"\n[method_options]\ndesign_point_start = { \"shake.frequency_hz\" = 2.5 }";
  const Study s = io::parse_study(rare_study("importance", event), "s.toml");
  const std::vector<double>& x = s.rare_event->options.design_point_start;
  ASSERT_EQ(x.size(), 2u);
  EXPECT_EQ(x[0], 2.5);
  EXPECT_TRUE(std::isnan(x[1]));
  EXPECT_TRUE(io::parse_study(rare_study("form", "region = \"sdh\""), "s.toml").rare_event->options.design_point_start.empty());
  const std::string unknown = error_of(rare_study("form", "region = \"sdh\"\n[method_options]\ndesign_point_start = { head_masss = 1.0 }"));
  EXPECT_NE(unknown.find("s.toml"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("no [[random]] variable is named 'head_masss'"), std::string::npos) << unknown;
  const std::string outside = error_of(rare_study("sorm", "region = \"sdh\"\n[method_options]\ndesign_point_start = { \"shake.frequency_hz\" = -1.0 }"));
  EXPECT_NE(outside.find("-1.0 lies outside the support of 'shake.frequency_hz' (lognormal)"), std::string::npos) << outside;
  const std::string subset = error_of(rare_study("subset", "region = \"sdh\"\n[method_options]\ndesign_point_start = { head_mass = 1.0 }"));
  EXPECT_NE(subset.find("design_point_start: is used by form, sorm and importance only"), std::string::npos) << subset;
}

TEST(RareEventStudy, MarginsFollowTheThresholdsAndTheTorqueLimits) {
  const injury::InjuryThresholds th = thresholds_4_5mo();
  const PreparedStudy p = io::prepare_study(io::parse_study(rare_study("crude", "region = \"sdh\"\nfilter = true"), "s.toml"));
  const ResolvedEvent region = resolve_event(p, th);
  TrialResult t;
  t.peaks[PeakId::kAngularAcceleration].value = 2.0 * th.sdh_alpha_rad_per_s2;
  t.peaks[PeakId::kAngularVelocity].value = 1.5 * th.sdh_omega_rad_per_s;
  // Half of every limit: ratio 0.5, strength margin 0.5; region margin min(1, 0.5) = 0.5.
  for (size_t j = 0; j < 3; ++j) {
    t.peak_positive_torque_Nm[j] = 0.5 * p.arm.torque_limits[j].positive_Nm;
    t.peak_negative_torque_Nm[j] = 0.25 * p.arm.torque_limits[j].negative_Nm;
  }
  EXPECT_DOUBLE_EQ(torque_ratio(p, t), 0.5);
  EXPECT_DOUBLE_EQ(event_margin(region, p, t), 0.5);
  t.peak_negative_torque_Nm[2] = 1.2 * p.arm.torque_limits[2].negative_Nm;  // the wrist beyond its ulnar limit
  EXPECT_NEAR(event_margin(region, p, t), -0.2, 1e-12);
  t.peak_negative_torque_Nm[2] = 0;
  t.peaks[PeakId::kAngularVelocity].value = 0.9 * th.sdh_omega_rad_per_s;  // α over, ω under: outside (SPEC §7)
  EXPECT_NEAR(event_margin(region, p, t), -0.1, 1e-12);
  t.status = TrialStatus::kSolverFailed;
  EXPECT_EQ(event_margin(region, p, t), -1.0);

  const PreparedStudy q = io::prepare_study(io::parse_study(rare_study("crude", "output = \"peak_angular_velocity_rad_per_s\"\nthreshold = \"concussion\""), "s.toml"));
  const ResolvedEvent omega = resolve_event(q, th);
  EXPECT_EQ(omega.threshold, th.concussion_omega_rad_per_s);
  TrialResult u;
  u.peaks[PeakId::kAngularVelocity].value = 1.25 * th.concussion_omega_rad_per_s;
  u.peak_positive_torque_Nm = {1e6, 1e6, 1e6};  // no filter: the torques do not count
  EXPECT_NEAR(event_margin(omega, q, u), 0.25, 1e-12);

  const PreparedStudy c = io::prepare_study(io::parse_study(rare_study("crude", "output = \"max_contact_force_N\"\nthreshold = \"sdh\""), "s.toml"));
  try {
    resolve_event(c, th);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no named threshold"), std::string::npos) << e.what();
  }
}

TEST(RareEventStudyFile, ShippedExamplesParseAndPrepare) {
  for (const char* name : {"r-subset-omega-sdh-4.5mo.toml", "r-importance-omega-sdh-4.5mo.toml", "r-form-alpha-sdh-filtered-4.5mo.toml"}) {
    const PreparedStudy p = io::prepare_study(io::read_study_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/rare-event/" + name));
    ASSERT_TRUE(p.study.rare_event) << name;
    EXPECT_NO_THROW(resolve_event(p, thresholds_4_5mo())) << name;
  }
  const PreparedStudy s = io::prepare_study(io::read_study_file(std::string(AHTSIM_SOURCE_DIR) + "/examples/rare-event/s-sobol-4.5mo.toml"));
  ASSERT_TRUE(s.study.sobol);
  EXPECT_EQ(s.study.random.size(), 22u);  // design (d)'s variables: 5 of the shake, 17 of the infant
  EXPECT_EQ(s.study.sobol->base_size, 250);
  EXPECT_EQ(s.study.sobol->estimator, SobolEstimator::kJansen);
}

class RareEventStudyStore : public ahtsim::testing::TempDirTest {
 protected:
  RareEventStudyStore() : TempDirTest("rare") {}
};

TEST_F(RareEventStudyStore, ARunAgainReusesEveryStoredEvaluation) {
  const PreparedStudy p = io::prepare_study(io::parse_study(rare_study("crude", "output = \"peak_angular_velocity_rad_per_s\"\nthreshold = 5.0\n[method_options]\nbatch_size = 4"), path("s.toml")));
  RareEventStudyResult first, second;
  {
    Store s(path("r.sqlite"), p, io::format_model(p.model));
    first = run_rare_event_study(p, thresholds_4_5mo(), s, 2);
  }
  EXPECT_EQ(first.model_runs, 16);
  EXPECT_EQ(first.estimate.simulations, 16);
  {
    Store s(path("r.sqlite"), p, io::format_model(p.model));
    EXPECT_EQ(s.evaluations().size(), 16u);
    second = run_rare_event_study(p, thresholds_4_5mo(), s, 1);
  }
  EXPECT_EQ(second.model_runs, 0);
  EXPECT_EQ(second.reused, 16);
  EXPECT_EQ(second.estimate.probability, first.estimate.probability);
  // The events are the stored trials' own verdicts.
  long events = 0;
  for (const auto& [key, t] : Store::open_read_only(path("r.sqlite")).evaluations())
    events += t.status == TrialStatus::kOk && t.peaks[PeakId::kAngularVelocity].value > 5.0;
  EXPECT_EQ(first.estimate.events, events);
  // The export lists every evaluation (not only the header): its inputs and peak ω as stored.
  const auto evaluations = Store::open_read_only(path("r.sqlite")).evaluations();
  const std::string csv = format_trials_csv(Store::open_read_only(path("r.sqlite")));
  std::vector<std::string> lines;
  for (size_t b = 0, e; b < csv.size(); b = e + 1) lines.push_back(csv.substr(b, (e = csv.find('\n', b)) - b));
  ASSERT_EQ(lines.size(), 17u) << csv;
  EXPECT_EQ(lines[0].rfind("trial,status,reason,shake.frequency_hz,head_mass,peak_angular_velocity_rad_per_s,", 0), 0u) << lines[0];
  for (size_t i = 0; i < evaluations.size(); ++i) {
    const TrialResult& t = evaluations[i].second;
    EXPECT_EQ(lines[i + 1].rfind(fmt::format("{},{},{},{},{},{},", i, to_string(t.status), t.reason, t.inputs[0], t.inputs[1],
                                             t.peaks[PeakId::kAngularVelocity].value), 0),
              0u)
        << lines[i + 1];
  }
  EXPECT_NE(Store::open_read_only(path("r.sqlite")).meta("rare_event_result").find("\"method\": \"crude\""), std::string::npos);
  // The report page shows the probability and the study's provenance.
  const Store read = Store::open_read_only(path("r.sqlite"));
  ASSERT_TRUE(report::has_rare_event_result(read));
  const std::string html = report::format_rare_event_report(read);
  EXPECT_NE(html.find("Clopper-Pearson 95 % interval"), std::string::npos);
  EXPECT_NE(html.find("rare test"), std::string::npos);
  // The result (summary.json's text) records what produced it.
  const nlohmann::json j = nlohmann::json::parse(read.meta("rare_event_result"));
  const nlohmann::json& v = j.at("provenance");
  EXPECT_EQ(v.at("seed").get<uint64_t>(), 7u);
  EXPECT_EQ(v.at("accuracy").get<double>(), 1e-5);
  EXPECT_EQ(v.at("model").at("name").get<std::string>(), p.model.name);
  EXPECT_EQ(v.at("model").at("parameters").at("head_mass").get<double>(), p.model.parameters[p.parameter_index[1]].value);
  EXPECT_EQ(v.at("model").at("model_file").get<std::string>(), io::format_model(p.model));
  EXPECT_EQ(v.at("study").at("text").get<std::string>(), p.study.text);
  EXPECT_EQ(v.at("random_variables").size(), 2u);
  EXPECT_EQ(v.at("random_variables")[0].at("distribution").get<std::string>(), "lognormal");
  EXPECT_FALSE(v.at("ahtsim_version").get<std::string>().empty());
}

// Subset simulation stopped by max_levels short of an event no trial can reach (ω over 1000
// rad/s in a 0.3-s shake): the result is the bound P(g > γ_2) ≈ p0², not an estimate, and the
// store's result, the printed summary and the report say so, with every level's threshold.
TEST_F(RareEventStudyStore, SubsetAtItsLevelLimitRecordsTheBoundAndTheLevels) {
  const PreparedStudy p = io::prepare_study(io::parse_study(
      rare_study("subset", "output = \"peak_angular_velocity_rad_per_s\"\nthreshold = 1000.0\n[method_options]\nbatch_size = 20\nmax_levels = 2", 40),
      path("s.toml")));
  RareEventStudyResult r;
  {
    Store s(path("r.sqlite"), p, io::format_model(p.model));
    r = run_rare_event_study(p, thresholds_4_5mo(), s, 2);
  }
  ASSERT_TRUE(r.estimate.upper_bound);
  EXPECT_EQ(r.estimate.probability, 0.0);
  EXPECT_NEAR(*r.estimate.upper_bound, 0.01, 0.003);
  EXPECT_EQ(r.estimate.simulations, 80);
  const Store read = Store::open_read_only(path("r.sqlite"));
  const nlohmann::json j = nlohmann::json::parse(read.meta("rare_event_result"));
  EXPECT_EQ(j.at("upper_bound").get<double>(), *r.estimate.upper_bound);
  ASSERT_EQ(j.at("levels").size(), 2u);
  EXPECT_LT(j.at("levels")[1].at("threshold").get<double>(), 0.0);
  std::ostringstream printed;
  print_rare_event_result(printed, read.meta("rare_event_result"));
  EXPECT_NE(printed.str().find("no level reached the event: P <= "), std::string::npos) << printed.str();
  const std::string html = report::format_rare_event_report(read);
  EXPECT_NE(html.find("Subset levels"), std::string::npos);
  EXPECT_NE(html.find("No level reached the event"), std::string::npos);
}

TEST_F(RareEventStudyStore, SobolStudyStoresItsIndicesAndReusesItsTrials) {
  std::string text = rare_study("crude", "region = \"sdh\"");
  text.replace(text.find("method = \"crude\"\n"), 17, "");
  const std::string event = "[event]\nregion = \"sdh\"\n";
  text.replace(text.find(event), event.size(), "[sobol]\nestimator = \"jansen\"\nbase_size = 4\nbootstrap_size = 10\n");
  const PreparedStudy p = io::prepare_study(io::parse_study(text, path("s.toml")));
  ASSERT_TRUE(p.study.sobol);
  std::string json;
  {
    Store s(path("r.sqlite"), p, io::format_model(p.model));
    json = run_sobol_study(p, s, 2);
    EXPECT_EQ(s.evaluations().size(), 16u);  // N (d + 2) = 4 × 4 pick-freeze points
  }
  EXPECT_NE(json.find("\"estimator\": \"jansen\""), std::string::npos) << json;
  EXPECT_NE(json.find("peak_angular_velocity_rad_per_s within strength"), std::string::npos) << json;
  EXPECT_NE(json.find("\"model_runs\": 16"), std::string::npos) << json;
  const nlohmann::json j = nlohmann::json::parse(json);
  EXPECT_EQ(j.at("provenance").at("seed").get<uint64_t>(), 7u);
  for (const auto& row : j.at("outputs").at("peak_angular_velocity_rad_per_s")) EXPECT_TRUE(row.at("abs_pearson_rho").is_number());
  Store s(path("r.sqlite"), p, io::format_model(p.model));
  const std::string again = run_sobol_study(p, s, 1);
  EXPECT_NE(again.find("\"model_runs\": 0"), std::string::npos) << again;
}

}  // namespace
}  // namespace ahtsim::study
