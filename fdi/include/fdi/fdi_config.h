// The classifier's whole configuration as config/fdi.yaml holds it: how the 747 model set is
// built and how the classifier decides.
#pragma once

#include "fdi/b747_models.h"
#include "fdi/classifier.h"

namespace b747::fdi {

struct FdiConfig {
  B747ModelParams models;
  ClassifierParams classifier;

  template <class V>
  void visit(V& v) {
    v.field("models", models);
    v.field("classifier", classifier);
  }
  template <class C>
  void check(C& c) const {
    if (models.sample_time_s != classifier.sample_time_s) {
      c.fail("classifier.sample_time_s", "differs from models.sample_time_s");
    }
  }
};

}  // namespace b747::fdi
