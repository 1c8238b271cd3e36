#include "ClusteringOptions.h"

#include <CLI/CLI.hpp>

#include <cstring>
#include <utility>

#include "Console.h"
#include "cndt_octomap/SemanticKittiLabels.h"

namespace cndt::cli {
namespace {

std::string defaultClassNames() {
  std::string names;
  for (uint16_t id : defaultClusterableClasses()) {
    const SemanticLabel* label = findSemanticLabel(id);
    if (!names.empty()) names += ",";
    names += label ? label->name : std::to_string(id);
  }
  return names;
}

// A class given by SemanticKITTI name ("car") or id ("10").
uint16_t classFromText(const std::string& text) {
  try {
    return semanticClassByName(text);
  } catch (const std::invalid_argument&) {
  }
  try {
    size_t used = 0;
    const unsigned long id = std::stoul(text, &used);
    if (used == text.size() && id <= 0xFFFFu) return static_cast<uint16_t>(id);
  } catch (const std::exception&) {
  }
  throw UsageError("--cluster-classes: '" + text +
                   "' is neither a SemanticKITTI class name nor a class id (run `cndt labels` for the table)");
}

}  // namespace

template <typename T>
void ClusteringOptions::bind(CLI::App& group, const std::string& name, T ClusteringSettings::*field,
                             const std::string& help) {
  CLI::Option* option = group.add_option(name, values_.*field, help)->capture_default_str();
  bindings_.push_back({option, [field](ClusteringSettings& into, const ClusteringSettings& from) {
                         into.*field = from.*field;
                       }});
}

void ClusteringOptions::addTo(CLI::App& app, bool continues_maps) {
  CLI::App& g = *app.add_option_group(
      "Clustering (c-ndt-om)",
      std::string("Object clusters and membership.") +
          (continues_maps ? " With --update the map's saved values are kept unless given here." : ""));
  flags_.push_back(g.add_flag("--no-clustering", no_clustering_,
                              "No clusters: c-ndt-om then gives exactly the ndt-om map (default: clustering on)"));
  flags_.push_back(g.add_flag("--instance-aware", instance_aware_,
                              "Join only cells of the same instance id as well as class, so that adjacent "
                              "objects of one class stay apart (default: off)"));
  classes_option_ = g.add_option("--cluster-classes", classes_,
                                 "Classes whose cells are clustered, as SemanticKITTI names or ids, "
                                 "comma-separated (default: the movable and moving groups: " +
                                     defaultClassNames() + ")")
                        ->delimiter(',')
                        ->type_name("CLASS,...")
                        ->default_str("");
  membership_test_ = toString(values_.membership_test);
  membership_test_option_ =
      g.add_option("--membership-test", membership_test_,
                   "How a cell's membership delta is estimated: beta-binomial (posterior that the cell shares "
                   "the cluster's hit rate), pearson (the paper's chi-square p-value), chi2-density (the "
                   "reference code's variant)")
          ->check(CLI::IsMember({"beta-binomial", "pearson", "chi2-density"}))
          ->capture_default_str();
  bind(g, "--w-own", &ClusteringSettings::w_own, "Weight of a cell's own evidence L_i (>= 0)");
  bind(g, "--w-cluster", &ClusteringSettings::w_cluster,
       "Weight of the evidence shared by the cluster, delta_i * sum_j delta_j S_j (>= 0)");
  bind(g, "--membership-prior", &ClusteringSettings::membership_prior,
       "Prior probability pi that a cell belongs to its cluster (beta-binomial test), in (0, 1)");
  bind(g, "--leave-threshold", &ClusteringSettings::leave_threshold,
       "A cell whose membership falls below this leaves its cluster, in [0, 1)");
  bind(g, "--evidence-decay", &ClusteringSettings::evidence_decay,
       "gamma: recent hit/pass counts decay by this per observation, in (0, 1] (1 = lifetime counts)");
  flags_.push_back(g.add_flag("--share-all-evidence", share_all_,
                              "Ablation: share all of a member's evidence with its cluster, not only the "
                              "decisive part (default: decisive only)"));
  flags_.push_back(g.add_flag("--no-ghosts", no_ghosts_,
                              "Ablation: clear vacated members at once instead of keeping them as ghosts "
                              "while their cluster has an occupied member (default: keep ghosts)"));
  flags_.push_back(g.add_flag("--keep-new-occupants", keep_new_occupants_,
                              "Ablation: a hit of another class (or on a ghost) leaves the cell in its "
                              "cluster (default: it leaves)"));
}

ClusteringSettings ClusteringOptions::apply(const ClusteringSettings& base) const {
  ClusteringSettings settings = base;
  for (const Binding& b : bindings_)
    if (b.option->count() > 0) b.copy(settings, values_);
  if (no_clustering_) settings.enabled = false;
  if (instance_aware_) settings.instance_aware = true;
  if (share_all_) settings.share_decisive_only = false;
  if (no_ghosts_) settings.keep_ghosts = false;
  if (keep_new_occupants_) settings.eject_new_occupant = false;
  if (membership_test_option_->count() > 0) settings.membership_test = membershipTestFromString(membership_test_);
  if (classes_option_->count() > 0) {
    settings.clusterable_classes.clear();
    for (const std::string& text : classes_) settings.clusterable_classes.push_back(classFromText(text));
  }
  try {
    settings.validate();
  } catch (const std::invalid_argument& e) {
    std::string message = e.what();
    static const std::pair<const char*, const char*> names[] = {
        {"w_own", "--w-own"}, {"w_cluster", "--w-cluster"}, {"membership_prior", "--membership-prior"},
        {"leave_threshold", "--leave-threshold"}, {"evidence_decay", "--evidence-decay"}};
    for (const auto& [field, option] : names) {
      const size_t at = message.find(field);
      if (at != std::string::npos) message.replace(at, std::strlen(field), option);
    }
    throw UsageError("invalid clustering settings: " + message);
  }
  return settings;
}

bool ClusteringOptions::anyGiven() const {
  for (const CLI::Option* f : flags_)
    if (f->count() > 0) return true;
  if (membership_test_option_->count() > 0 || classes_option_->count() > 0) return true;
  for (const Binding& b : bindings_)
    if (b.option->count() > 0) return true;
  return false;
}

}  // namespace cndt::cli
