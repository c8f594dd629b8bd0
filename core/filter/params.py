"""Parameters of the particle filters, with thesis-like defaults (§V.3).

Angles are given in degrees here (what a user types) and converted inside
the filters.  Every field is documented; docs/filter.md lists them too.
"""

from dataclasses import dataclass, fields

from ..errors import InputError


@dataclass
class FilterParams:
    """Particle-filter parameters (graph filter; the surface filter uses the shared ones)."""

    # --- initialisation (§V.3.1) ---
    init_radius: float = 10.0  # m: the start density is restricted to the graph within max(this, 3·init_sigma)
    init_sigma: float = 4.0  # m: σ of the start N(start, σ² + σp²) on the graph, each place once (docs/filter.md)
    sigma_k_init: float = 0.10  # σk of k¹ ~ N(1, σk) (E. 120)
    # --- propagation (§V.3.2) ---
    p_uturn: float = 0.02  # p(demi-tour): probability that a particle turns back at a step
    beta_max_deg: float = 15.0  # βmax of β ~ U(−βmax, βmax), redrawn at each step (E. 118)
    sigma_k_walk: float = 0.005  # σ of the k random walk k ← k + N(0, σ) (E. 121–122; the thesis reuses σk)
    k_min: float = 0.5  # k is clipped to [k_min, k_max]
    k_max: float = 1.6  # upper bound of k
    alpha_probs: tuple = (0.15, 0.70, 0.15)  # P(α = 0, 1, 2) (E. 123)
    graph_noise: float = 0.15  # m: σ of the graph noise n_G in DU (E. 124)
    branch_proposal: str = "heading"  # addition: branch taken at nodes ∝ heading likelihood ("uniform": Figure 80)
    # --- heading update (§V.3.3.1) ---
    sigma_heading_drift_deg: float = -1.0  # σθ_PDR(t1) in °/√s of E. 125; negative: use Steps.sigma_heading
    sigma_heading_max_deg: float = 30.0  # cap of σθ_PDR(t) (addition: E. 125 grows without bound)
    heading_offset_deg: float = 30.0  # addition: magnetometer offset γ ~ U(−x, x) at init, x ≤ 90 (0: off)
    heading_offset_walk_deg: float = 0.5  # addition: σ of the per-step random walk of γ (tracks slow drift)
    # --- GNSS update (§V.3.3.2) ---
    gnss_snr_min: float = 25.0  # dB-Hz: mean SNR must be ≥ this (E. 127)
    gnss_hdop_max: float = 3.0  # HDOP must be ≤ this
    gnss_accuracy_max: float = 15.0  # m: used when the log has no SNR/HDOP: accuracy must be ≤ this
    gnss_satellites_min: int = 4  # used when the log has no SNR/HDOP: satellites in use must be ≥ this
    gnss_sigma: float = 5.0  # m: σ of Σ_GNSS (E. 128) when the fix has no accuracy estimate
    gnss_init_window: float = 5.0  # s: a fix initialises the filter only within this time of the first step
    # --- levels (barometer) ---
    level_sigma: float = 0.35  # levels: σ of the level likelihood beyond the dead zone
    level_deadzone: float = 0.5  # levels: level differences up to this are not penalised (stairs in progress)
    vertical_wrong_weight: float = 0.1  # relative chance of taking a stairs/lift edge away from the barometric level
    vertical_transfer_radius: float = 15.0  # m: off-level particles this near a stairs/lift go through
    # --- resampling, recovery (§V.3.4) ---
    resample_threshold: float = 0.5  # resample when Neff < this × Np (systematic resampling)
    vanish_likelihood: float = 1e-8  # all weights "vanish" when no particle's step likelihood exceeds this
    recovery_radius: float = 10.0  # m: re-spread radius around the last estimate after a vanishing
    lost_window: int = 5  # addition: steps over which the mean step likelihood Σω·L is watched
    lost_likelihood: float = 0.05  # addition: "lost" (recover too) when its geometric mean falls below this
    recovery_fast: float = 0.1  # augmented MCL: smoothing factor of the short-term average w_fast of Σω·L
    recovery_slow: float = 0.01  # augmented MCL: that of the long-term w_slow; share 1 − w_fast/w_slow re-drawn
    respread_share: float = 0.05  # share of the particles re-drawn around the estimate every respread_every steps
    respread_mass: float = 0.01  # share of the weight those particles hold together (0: no re-spread)
    respread_every: int = 10  # steps between two such re-spreads
    # --- surface filter baseline (§V.2.4, E. 114) ---
    surface_sigma_step: float = 0.10  # m: n_s
    surface_sigma_heading_deg: float = 8.0  # n_θ
    surface_init_sigma: float = 1.5  # m: σ of the initial scatter around the start
    # --- the replay's "map" model: surface particles with the graph as a prior (docs/filter.md) ---
    graph_prior_sigma: float = 1.0  # m: σ of the graph prior, floor + (1 − floor)·exp(−½ (d/σ)²), d to the graph
    graph_prior_floor: float = 0.1  # the prior's floor: the factor a step far off the graph costs at most

    def validate(self):
        """Raise ``InputError`` naming the first out-of-range parameter."""
        checks = {
            "init_radius": self.init_radius > 0, "init_sigma": self.init_sigma > 0,
            "sigma_k_init": self.sigma_k_init >= 0, "p_uturn": 0 <= self.p_uturn <= 1,
            "beta_max_deg": 0 <= self.beta_max_deg < 90, "sigma_k_walk": self.sigma_k_walk >= 0,
            "k_min": 0 < self.k_min < self.k_max, "graph_noise": self.graph_noise >= 0,
            "sigma_heading_max_deg": self.sigma_heading_max_deg > 0,
            "heading_offset_deg": 0 <= self.heading_offset_deg <= 90,
            "heading_offset_walk_deg": self.heading_offset_walk_deg >= 0,
            "gnss_sigma": self.gnss_sigma > 0, "level_sigma": self.level_sigma > 0,
            "level_deadzone": self.level_deadzone >= 0, "vertical_wrong_weight": self.vertical_wrong_weight >= 0,
            "resample_threshold": 0 <= self.resample_threshold <= 1,
            "vanish_likelihood": 0 <= self.vanish_likelihood < 1, "recovery_radius": self.recovery_radius > 0,
            "lost_window": self.lost_window >= 1, "lost_likelihood": 0 <= self.lost_likelihood < 1,
            "recovery_fast": 0 <= self.recovery_fast <= 1,
            "recovery_slow": 0 <= self.recovery_slow <= self.recovery_fast,
            "respread_share": 0 <= self.respread_share <= 1, "respread_mass": 0 <= self.respread_mass < 1,
            "respread_every": self.respread_every >= 1,
            "graph_prior_sigma": self.graph_prior_sigma > 0, "graph_prior_floor": 0 < self.graph_prior_floor <= 1,
            "branch_proposal": self.branch_proposal in ("heading", "uniform"),
            "alpha_probs": len(self.alpha_probs) == 3 and min(self.alpha_probs) >= 0 and sum(self.alpha_probs) > 0,
        }
        for name, ok in checks.items():
            if not ok:
                raise InputError(f"filter parameter {name}={getattr(self, name)!r} is out of range", field=name)
        return self


def param_names():
    """Names of the :class:`FilterParams` fields, in declaration order."""
    return [f.name for f in fields(FilterParams)]


#: Parameter → (label, help) for the replay dock and the Processing dialog (one vocabulary).
PARAMETER_HELP = {
    "init_radius": ("Start search radius (m)", "The start density is restricted to the graph within this distance "
                                               "(or 3 × the start σ, if larger) of the start (§V.3.1)."),
    "init_sigma": ("Start σ (m)", "Uncertainty of the start when it states none (START without START_SIGMA): "
                                  "particles are drawn from N(start, σ²) on the graph, each place counted once."),
    "sigma_k_init": ("σk initial", "σk of the initial step-length scale k¹ ~ N(1, σk) (E. 120)."),
    "p_uturn": ("p(U-turn)", "p(demi-tour): probability that a particle reverses its direction δ at a step."),
    "beta_max_deg": ("βmax (°)", "Bound of the misalignment β ~ U(−βmax, βmax), redrawn at every step (E. 118)."),
    "sigma_k_walk": ("σk random walk", "σ of the random walk of the step scale k ← k + N(0, σk) (E. 121–122)."),
    "k_min": ("k min", "Lower bound of the step-length scale k."),
    "k_max": ("k max", "Upper bound of the step-length scale k."),
    "alpha_probs": ("P(α = 0, 1, 2)", "Step-detection correction α ∈ {0, 1, 2}: missed / right / extra step, "
                                      "redrawn each step with these probabilities (E. 123)."),
    "graph_noise": ("Graph noise n_G (m)", "σ of the Gaussian graph noise n_G in DU = k·s·δ·α + n_G + Dp (E. 124)."),
    "sigma_heading_drift_deg": ("σθ_PDR(t1) (°/√s)", "Heading drift of the PDR, σθ_PDR(t) = σθ_PDR(t1)·√(t − t1) "
                                                     "(E. 125); negative: the PDR's own value."),
    "sigma_heading_max_deg": ("σθ_PDR max (°)", "Cap of σθ_PDR(t) in the heading likelihood (E. 126)."),
    "heading_offset_deg": ("Heading offset γ (°)", "Initial magnetometer offset γ ~ U(−x, x) estimated per particle "
                                                   "(PedNav addition; 0 switches it off)."),
    "heading_offset_walk_deg": ("γ random walk (°)", "σ of the per-step random walk of the heading offset γ."),
    "gnss_snr_min": ("GNSS SNR min (dB-Hz)", "Rejection test: a fix is used only if its mean SNR ≥ this "
                                             "(§V.3.3.2.1, E. 127)."),
    "gnss_hdop_max": ("GNSS HDOP max", "Rejection test: a fix is used only if its HDOP ≤ this."),
    "gnss_accuracy_max": ("GNSS accuracy max (m)", "Used when the log has no SNR/HDOP: reported accuracy ≤ this."),
    "gnss_satellites_min": ("GNSS satellites min", "Used when the log has no SNR/HDOP: satellites in use ≥ this."),
    "gnss_sigma": ("σ GNSS (m)", "σ of Σ_GNSS in the GNSS likelihood (E. 128–130) when a fix has no accuracy."),
    "gnss_init_window": ("GNSS init window (s)", "A fix initialises the filter only within this time of the "
                                                 "first step."),
    "level_sigma": ("σ level", "Width of the barometric level likelihood."),
    "level_deadzone": ("Level dead zone", "Level differences up to this are not penalised."),
    "vertical_wrong_weight": ("Wrong-way stairs weight", "Relative chance of taking a stairs/lift edge against the "
                                                         "barometric level change."),
    "vertical_transfer_radius": ("Vertical transfer radius (m)", "Particles on the wrong level this close to stairs "
                                                                 "or a lift move through it."),
    "resample_threshold": ("Resampling threshold", "Resample (systematic) when Neff < this × Np (§V.3.4, E. 131)."),
    "vanish_likelihood": ("Vanishing likelihood", "All weights vanish when no particle's step likelihood exceeds "
                                                  "this: the filter recovers around the last estimate."),
    "recovery_radius": ("Recovery radius (m)", "Re-spread radius around the last estimate after all weights "
                                               "vanished, and of the particles injected when the evidence falls."),
    "lost_window": ("Lost window (steps)", "Steps over which the mean step likelihood is watched for a lost filter."),
    "lost_likelihood": ("Lost likelihood", "The filter is lost (and recovers) when the geometric mean of its step "
                                           "likelihood over the window falls below this."),
    "recovery_fast": ("Evidence average, fast", "Augmented MCL: smoothing factor of the short-term average of the "
                                                "step evidence."),
    "recovery_slow": ("Evidence average, slow", "Augmented MCL: smoothing of the long-term average; a share "
                                                "1 − fast/slow of the particles is re-drawn around the estimate."),
    "respread_share": ("Re-spread share", "Share of the particles re-drawn around the estimate every few steps, so "
                                          "that a hypothesis the resampling dropped can come back."),
    "respread_mass": ("Re-spread weight", "Share of the weight those re-drawn particles hold together "
                                          "(0: no re-spread)."),
    "respread_every": ("Re-spread every (steps)", "Steps between two re-spreads."),
    "surface_sigma_step": ("Surface n_s (m)", "Surface filter baseline: step-length noise n_s (§V.2.4, E. 114)."),
    "surface_sigma_heading_deg": ("Surface n_θ (°)", "Surface filter baseline: heading noise n_θ (E. 114)."),
    "surface_init_sigma": ("Surface init σ (m)", "Surface filter baseline: σ of the initial scatter."),
    "graph_prior_sigma": ("Graph prior σ (m)", "Map model (walkable polygons and graph): particles move freely "
                                              "inside the walkable polygons, weighted per step by "
                                              "floor + (1 − floor)·exp(−½ (d/σ)²), d their distance to the graph."),
    "graph_prior_floor": ("Graph prior floor", "Map model: the factor a step far off the graph costs at most "
                                               "(1: the graph is ignored, the surface filter)."),
}
