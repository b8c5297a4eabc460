#pragma once
// The decay schedules of the SOM's training, with the defaults of Table 4.4.
//
// Decisions the thesis leaves open (docs/cognition.md):
//   * T (Table 4.4, "the number of learning") counts EPOCHS: one epoch presents every training
//     pattern once, in a freshly shuffled order. Training makes T * N single updates (2-18).
//   * The learning step t of (2-13) and (2-19) is measured in epochs and advances by 1/N per
//     single update, so the decay is smooth within an epoch: update k (0-based) uses t = k / N.
//   * lambda = T / ln(sigma0) (2-14), so sigma falls from sigma0 at t = 0 to 1 at t = T.
//   * tau of (2-19) defaults to T (as Haykin pairs it with (2-14)), so eta falls from eta0 to
//     eta0 / e at t = T.

namespace conbe::som {

struct Schedule {
  double epochs = 200.0;       // T, Table 4.4; epochs
  double eta0 = 0.08;          // eta_0, Table 4.4
  double sigma0 = 15.0;        // sigma_0, Table 4.4; lattice units
  double tau_epochs = 200.0;   // tau of (2-19); epochs (our choice: = T)

  /// lambda of (2-14), in epochs. Requires sigma0 > 1.
  [[nodiscard]] double lambda_epochs() const;
  /// sigma(t) of (2-13), t in epochs.
  [[nodiscard]] double sigma(double t_epochs) const;
  /// eta(t) of (2-19), t in epochs.
  [[nodiscard]] double eta(double t_epochs) const;

  /// Throws std::invalid_argument naming the field when a value is out of its domain.
  void validate() const;
};

}  // namespace conbe::som
