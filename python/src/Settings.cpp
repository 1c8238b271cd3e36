// The settings as Python classes with the C++ names and defaults:
// UpdateMode, NdtSensorModel (with kitti(), paper(), cleaning()),
// MembershipTest, ClusteringSettings, ClassifySettings, ScanUpdateStats.
// Fields are plain attributes; validation happens where C++ does it (the
// tree's setters, or validate()).
#include "Bindings.h"

#include <pybind11/stl.h>

#include <sstream>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/eval/PointClassification.h"

namespace cndt::python {

namespace py = pybind11;

namespace {

template <typename T>
void addCopy(py::class_<T>& c) {
  c.def("__copy__", [](const T& self) { return T(self); });
  c.def("__deepcopy__", [](const T& self, py::dict) { return T(self); }, py::arg("memo"));
}

void bindSensorModel(py::module_& m) {
  py::class_<NdtSensorModel> c(m, "NdtSensorModel",
                               "Parameters of the NDT-OM sensor model and the range limits of the points "
                               "(cndt::NdtSensorModel). The defaults drop no point.");
  c.def(py::init<>())
      .def_readwrite("eta", &NdtSensorModel::eta, "Strength of the free evidence of a ray through a Gaussian, in [0, 0.5]")
      .def_readwrite("prob_hit", &NdtSensorModel::prob_hit, "Per-point probability that the endpoint cell is occupied")
      .def_readwrite("prob_miss", &NdtSensorModel::prob_miss,
                     "Per-point probability for a traversed cell that has no valid Gaussian")
      .def_readwrite("sensor_noise_m", &NdtSensorModel::sensor_noise_m, "Range noise of the sensor (m)")
      .def_readwrite("clamp_max_log_odds", &NdtSensorModel::clamp_max_log_odds, "Upper log-odds clamp")
      .def_readwrite("clamp_min_log_odds", &NdtSensorModel::clamp_min_log_odds, "Lower log-odds clamp")
      .def_readwrite("max_point_count", &NdtSensorModel::max_point_count, "Cap on a cell's point count N")
      .def_readwrite("min_points_for_gaussian", &NdtSensorModel::min_points_for_gaussian,
                     "Points a cell needs before its Gaussian is used by the ray model")
      .def_readwrite("eigenvalue_ratio", &NdtSensorModel::eigenvalue_ratio,
                     "Covariance eigenvalues are raised to at least lambda_max / this")
      .def_readwrite("min_range_m", &NdtSensorModel::min_range_m, "Points closer than this are dropped (m)")
      .def_readwrite("max_range_m", &NdtSensorModel::max_range_m, "Points farther than this are no hits (m); inf: no limit")
      .def_readwrite("decisive_likelihood", &NdtSensorModel::decisive_likelihood,
                     "p_th: a pass with Gaussian likelihood above this is decisive")
      .def_readwrite("decisive_needs_free_evidence", &NdtSensorModel::decisive_needs_free_evidence,
                     "Decisive means h (1 - e) > p_th rather than h > p_th")
      .def_readwrite("judge_new_cells_by_scan_gaussian", &NdtSensorModel::judge_new_cells_by_scan_gaussian,
                     "A traversed cell without a map Gaussian but hit in this scan is judged by the scan's Gaussian")
      .def_readwrite("min_pass_probability", &NdtSensorModel::min_pass_probability, "Lower bound on p of a pass")
      .def_static("kitti", &NdtSensorModel::kitti, "The defaults with the paper's KITTI range limits (2.5-120 m)")
      .def_static("paper", &NdtSensorModel::paper, "kitti() with the reference's +-255 clamp and decisive test")
      .def_static("cleaning", &NdtSensorModel::cleaning,
                  "The settings recommended for cleaning: kitti() with p_miss 0.49 and a free clamp of -30")
      .def("validate", &NdtSensorModel::validate, "Raises ValueError naming the first parameter out of range")
      .def("__eq__", [](const NdtSensorModel& a, const NdtSensorModel& b) {
        return a.eta == b.eta && a.prob_hit == b.prob_hit && a.prob_miss == b.prob_miss &&
               a.sensor_noise_m == b.sensor_noise_m && a.clamp_max_log_odds == b.clamp_max_log_odds &&
               a.clamp_min_log_odds == b.clamp_min_log_odds && a.max_point_count == b.max_point_count &&
               a.min_points_for_gaussian == b.min_points_for_gaussian && a.eigenvalue_ratio == b.eigenvalue_ratio &&
               a.min_range_m == b.min_range_m && a.max_range_m == b.max_range_m &&
               a.decisive_likelihood == b.decisive_likelihood &&
               a.decisive_needs_free_evidence == b.decisive_needs_free_evidence &&
               a.judge_new_cells_by_scan_gaussian == b.judge_new_cells_by_scan_gaussian &&
               a.min_pass_probability == b.min_pass_probability;
      })
      .def("__repr__", [](const NdtSensorModel& s) {
        std::ostringstream o;
        o << "NdtSensorModel(eta=" << s.eta << ", prob_hit=" << s.prob_hit << ", prob_miss=" << s.prob_miss
          << ", clamp_min_log_odds=" << s.clamp_min_log_odds << ", min_range_m=" << s.min_range_m
          << ", max_range_m=" << s.max_range_m << ", ...)";
        return o.str();
      });
  addCopy(c);
}

void bindClustering(py::module_& m) {
  py::enum_<MembershipTest>(m, "MembershipTest", "How a cell's membership in its cluster is estimated")
      .value("BetaBinomial", MembershipTest::BetaBinomial)
      .value("PearsonPValue", MembershipTest::PearsonPValue)
      .value("ChiSquareDensity", MembershipTest::ChiSquareDensity);
  m.def("membership_test_from_string", &membershipTestFromString, py::arg("name"),
        "\"beta-binomial\", \"pearson\" or \"chi2-density\" as a MembershipTest (ValueError otherwise)");

  py::class_<ClusteringSettings> c(m, "ClusteringSettings",
                                   "Settings of the C-NDT-OM clustering (cndt::ClusteringSettings)");
  c.def(py::init<>())
      .def_readwrite("enabled", &ClusteringSettings::enabled, "False: no clusters (c-ndt-om gives the ndt-om map)")
      .def_readwrite("clusterable_classes", &ClusteringSettings::clusterable_classes,
                     "Classes whose cells are clustered (a list; assign a new list to change it)")
      .def_readwrite("instance_aware", &ClusteringSettings::instance_aware, "Join only cells of the same instance id")
      .def_readwrite("w_own", &ClusteringSettings::w_own, "Weight of a cell's own evidence")
      .def_readwrite("w_cluster", &ClusteringSettings::w_cluster, "Weight of the shared evidence")
      .def_readwrite("membership_test", &ClusteringSettings::membership_test)
      .def_readwrite("membership_prior", &ClusteringSettings::membership_prior, "Prior probability of membership")
      .def_readwrite("leave_threshold", &ClusteringSettings::leave_threshold,
                     "A cell whose membership falls below this leaves its cluster")
      .def_readwrite("evidence_decay", &ClusteringSettings::evidence_decay, "gamma: decay of the recent evidence counts")
      .def_readwrite("share_decisive_only", &ClusteringSettings::share_decisive_only, "Rule 1")
      .def_readwrite("keep_ghosts", &ClusteringSettings::keep_ghosts, "Rule 2")
      .def_readwrite("eject_new_occupant", &ClusteringSettings::eject_new_occupant, "Rule 3")
      .def("is_clusterable", &ClusteringSettings::isClusterable, py::arg("class_id"))
      .def("validate", &ClusteringSettings::validate, "Raises ValueError naming the first parameter out of range")
      .def("__repr__", [](const ClusteringSettings& s) {
        std::ostringstream o;
        o << "ClusteringSettings(enabled=" << (s.enabled ? "True" : "False") << ", instance_aware="
          << (s.instance_aware ? "True" : "False") << ", w_own=" << s.w_own << ", w_cluster=" << s.w_cluster
          << ", membership_prior=" << s.membership_prior << ", ...)";
        return o.str();
      });
  addCopy(c);
  m.def("default_clusterable_classes", &defaultClusterableClasses,
        "SemanticKITTI's movable and moving classes, the default clusterable_classes");
}

void bindModes(py::module_& m) {
  py::enum_<UpdateMode>(m, "UpdateMode", "The three update models of one tree (cndt::UpdateMode)")
      .value("OctoMap", UpdateMode::OctoMap, "OctoMap's own model: a ray per point")
      .value("NdtOm", UpdateMode::NdtOm, "NDT-OM: a ray per scan-local Gaussian")
      .value("ClusteredNdtOm", UpdateMode::ClusteredNdtOm, "C-NDT-OM: NDT-OM evidence shared within object clusters");
  m.def("update_mode_from_string", &updateModeFromString, py::arg("name"),
        "\"octomap\", \"ndt-om\" or \"c-ndt-om\" as an UpdateMode (ValueError otherwise)");
  m.def("to_string", [](UpdateMode mode) { return std::string(toString(mode)); }, py::arg("mode"),
        "The mode's name as the CLI spells it");
  m.def("to_string", [](MembershipTest t) { return std::string(toString(t)); }, py::arg("test"));
}

void bindStats(py::module_& m) {
  py::class_<ScanUpdateStats>(m, "ScanUpdateStats", "What the last insert_point_cloud did (cndt::ScanUpdateStats)")
      .def_readonly("points_in", &ScanUpdateStats::points_in)
      .def_readonly("points_used", &ScanUpdateStats::points_used)
      .def_readonly("points_skipped", &ScanUpdateStats::points_skipped)
      .def_readonly("local_cells", &ScanUpdateStats::local_cells)
      .def_readonly("traversed_cells", &ScanUpdateStats::traversed_cells)
      .def_readonly("updated_cells", &ScanUpdateStats::updated_cells)
      .def_readonly("clusters_touched", &ScanUpdateStats::clusters_touched)
      .def_readonly("cluster_cells_updated", &ScanUpdateStats::cluster_cells_updated)
      .def_readonly("seconds_local_grid", &ScanUpdateStats::seconds_local_grid)
      .def_readonly("seconds_rays", &ScanUpdateStats::seconds_rays)
      .def_readonly("seconds_gather", &ScanUpdateStats::seconds_gather)
      .def_readonly("seconds_clusters", &ScanUpdateStats::seconds_clusters)
      .def_readonly("seconds_apply", &ScanUpdateStats::seconds_apply)
      .def_readonly("seconds_total", &ScanUpdateStats::seconds_total)
      .def("__repr__", [](const ScanUpdateStats& s) {
        std::ostringstream o;
        o << "ScanUpdateStats(points_in=" << s.points_in << ", points_used=" << s.points_used
          << ", updated_cells=" << s.updated_cells << ", seconds_total=" << s.seconds_total << ")";
        return o.str();
      });
}

void bindClassify(py::module_& m) {
  py::class_<eval::ClassifySettings> c(m, "ClassifySettings",
                                        "How points are kept or removed by the final map "
                                        "(cndt::eval::ClassifySettings); `cndt clean` uses recommended()");
  c.def(py::init<>())
      .def_readwrite("max_mahalanobis", &eval::ClassifySettings::max_mahalanobis,
                     "Gaussian gate in standard deviations; 0: occupancy alone (the default)")
      .def_readwrite("noise_floor_m", &eval::ClassifySettings::noise_floor_m, "Noise floor n of the gate (m)")
      .def_readwrite("threads", &eval::ClassifySettings::threads, "Threads for the look-ups (>= 1)")
      .def_static("recommended", &eval::ClassifySettings::recommended,
                  "The gate at 3 sigma with a 3 cm noise floor (what `cndt clean` uses)")
      .def("__repr__", [](const eval::ClassifySettings& s) {
        std::ostringstream o;
        o << "ClassifySettings(max_mahalanobis=" << s.max_mahalanobis << ", noise_floor_m=" << s.noise_floor_m
          << ", threads=" << s.threads << ")";
        return o.str();
      });
  addCopy(c);
}

}  // namespace

void bindSettings(py::module_& m) {
  bindModes(m);
  bindSensorModel(m);
  bindClustering(m);
  bindStats(m);
  bindClassify(m);
}

}  // namespace cndt::python
