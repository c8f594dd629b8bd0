"""Parameters of the particle filters, with thesis-like defaults (§V.3).

Angles are given in degrees here (what a user types) and converted inside the filters.  Each field
carries its label, unit, help and range (:mod:`pednav.core.parameters`); the dock and the Processing
dialog show them, docs/filter.md lists them too.
"""

from ..parameters import NON_NEGATIVE, POSITIVE, UNIT_INTERVAL, OneOf, Probabilities, Range, help_table, param, settings
from ..vocabulary import BRANCH_PROPOSALS, BranchProposal


@settings("filter parameter")
class FilterParams:
    """Particle-filter parameters (graph filter; the surface filter uses the shared ones)."""

    # --- initialisation (§V.3.1) ---
    init_radius: float = param(10.0, "Start search radius", unit="m", check=POSITIVE,
                               help=("The start density is restricted to the graph within this distance (or 3 × the"
                                     " start σ, if larger) of the start (§V.3.1)."))
    init_sigma: float = param(4.0, "Start uncertainty", unit="m", check=POSITIVE,
                              help=("Uncertainty of the start when it states none (START without START_SIGMA): "
                                    "particles are drawn from N(start, σ²) on the graph, each place counted once."))
    sigma_k_init: float = param(0.10, "Step-length scale spread at the start", check=NON_NEGATIVE,
                                help="σk of the initial step-length scale k¹ ~ N(1, σk) (E. 120).")
    # --- propagation (§V.3.2) ---
    p_uturn: float = param(0.02, "U-turn probability per step", check=UNIT_INTERVAL,
                           help="p(demi-tour): probability that a particle reverses its direction δ at a step.")
    beta_max_deg: float = param(15.0, "Largest heading misalignment", unit="°", check=Range(0, 90, hi_open=True),
                                help=("Bound of the misalignment β ~ U(−βmax, βmax), redrawn at every step (E. "
                                      "118)."))
    sigma_k_walk: float = param(0.005, "Step-length scale drift per step", check=NON_NEGATIVE,
                                help="σ of the random walk of the step scale k ← k + N(0, σk) (E. 121–122).")
    k_min: float = param(0.5, "Smallest step-length scale", check=POSITIVE,
                         help="Lower bound of the step-length scale k.")
    k_max: float = param(1.6, "Largest step-length scale",
                         help="Upper bound of the step-length scale k.")
    alpha_probs: tuple = param((0.15, 0.70, 0.15), "Missed / right / extra step probabilities", check=Probabilities(3),
                               help=("Step-detection correction α ∈ {0, 1, 2}: missed / right / extra step, redrawn"
                                     " each step with these probabilities (E. 123)."))
    graph_noise: float = param(0.15, "Position noise along the graph", unit="m", check=NON_NEGATIVE,
                               help="σ of the Gaussian graph noise n_G in DU = k·s·δ·α + n_G + Dp (E. 124).")
    branch_proposal: BranchProposal = param(BranchProposal.HEADING, "Branch taken at graph nodes",
                                            check=OneOf(BRANCH_PROPOSALS),
                                            help=("heading: a particle leaves a node along a segment with a chance "
                                                  "∝ the heading likelihood (PedNav addition); uniform: uniformly "
                                                  "among the other segments (Figure 80)."))
    # --- heading update (§V.3.3.1) ---
    sigma_heading_drift_deg: float = param(-1.0, "PDR heading drift", unit="°/√s",
                                           help=("Heading drift of the PDR, σθ_PDR(t) = σθ_PDR(t1)·√(t − t1) (E. "
                                                 "125); negative: the PDR's own value."))
    sigma_heading_max_deg: float = param(30.0, "Largest PDR heading uncertainty", unit="°", check=POSITIVE,
                                         help="Cap of σθ_PDR(t) in the heading likelihood (E. 126).")
    heading_offset_deg: float = param(0.0, "Compass offset range", unit="°", check=Range(0, 90),
                                      help=("Graph filter: initial magnetometer offset γ ~ U(−x, x) estimated per "
                                            "particle (PedNav addition; 0: γ starts at 0 and follows its random "
                                            "walk). Chosen by leaving one walk out (docs/filter.md)."))
    heading_offset_walk_deg: float = param(0.5, "Compass offset drift per step", unit="°", check=NON_NEGATIVE,
                                           help="σ of the per-step random walk of the heading offset γ.")
    heading_offset_lift_deg: float = param(30.0, "Compass offset change at a lift ride", unit="°", check=Range(0, 90),
                                           help=("Graph filter: at a lift ride (a level change the PDR classes as a "
                                                 "lift) every particle's heading offset γ moves by U(−x, x): a steel "
                                                 "cabin and another floor's magnetic field change the compass offset "
                                                 "(0: γ carries over)."))
    # --- GNSS update (§V.3.3.2) ---
    gnss_snr_min: float = param(25.0, "GNSS SNR min", unit="dB-Hz",
                                help=("Rejection test: a fix is used only if its mean SNR ≥ this (§V.3.3.2.1, E. "
                                      "127)."))
    gnss_hdop_max: float = param(3.0, "GNSS HDOP max",
                                 help="Rejection test: a fix is used only if its HDOP ≤ this.")
    gnss_accuracy_max: float = param(15.0, "GNSS accuracy max", unit="m",
                                     help="Used when the log has no SNR/HDOP: reported accuracy ≤ this.")
    gnss_satellites_min: int = param(4, "GNSS satellites min",
                                     help="Used when the log has no SNR/HDOP: satellites in use ≥ this.")
    gnss_sigma: float = param(5.0, "GNSS position uncertainty", unit="m", check=POSITIVE,
                              help="σ of Σ_GNSS in the GNSS likelihood (E. 128–130) when a fix has no accuracy.")
    gnss_init_window: float = param(5.0, "GNSS init window", unit="s",
                                    help="A fix initialises the filter only within this time of the first step.")
    # --- levels (barometer) ---
    level_sigma: float = param(0.35, "Level likelihood width", check=POSITIVE,
                               help="Width of the barometric level likelihood.")
    level_deadzone: float = param(0.5, "Level dead zone", check=NON_NEGATIVE,
                                  help="Level differences up to this are not penalised.")
    vertical_wrong_weight: float = param(0.1, "Wrong-way stairs weight", check=NON_NEGATIVE,
                                         help=("Relative chance of taking a stairs/lift edge against the barometric"
                                               " level change."))
    vertical_transfer_radius: float = param(15.0, "Vertical transfer radius", unit="m",
                                            help=("Particles on the wrong level this close to stairs or a lift move"
                                                  " through it."))
    # --- resampling, recovery (§V.3.4) ---
    resample_threshold: float = param(0.5, "Resampling threshold", check=UNIT_INTERVAL,
                                      help="Resample (systematic) when Neff < this × Np (§V.3.4, E. 131).")
    vanish_likelihood: float = param(1e-8, "Vanishing likelihood", check=Range(0, 1, hi_open=True),
                                     help=("All weights vanish when no particle's step likelihood exceeds this: the"
                                           " filter recovers around the last estimate."))
    recovery_radius: float = param(10.0, "Recovery radius", unit="m", check=POSITIVE,
                                   help=("Re-spread radius around the last estimate after all weights vanished, and"
                                         " of the particles injected when the evidence falls."))
    lost_window: int = param(5, "Lost window", unit="steps", check=Range(1),
                             help="Steps over which the mean step likelihood is watched for a lost filter.")
    lost_likelihood: float = param(0.05, "Lost likelihood", check=Range(0, 1, hi_open=True),
                                   help=("The filter is lost (and recovers) when the geometric mean of its step "
                                         "likelihood over the window falls below this."))
    recovery_fast: float = param(0.1, "Evidence average, fast", check=UNIT_INTERVAL,
                                 help=("Augmented MCL: smoothing factor of the short-term average of the step "
                                       "evidence."))
    recovery_slow: float = param(0.01, "Evidence average, slow", check=NON_NEGATIVE,
                                 help=("Augmented MCL: smoothing of the long-term average; a share 1 − fast/slow of"
                                       " the particles is re-drawn around the estimate."))
    respread_share: float = param(0.05, "Re-spread share", check=UNIT_INTERVAL,
                                  help=("Share of the particles re-drawn around the estimate every few steps, so "
                                        "that a hypothesis the resampling dropped can come back."))
    respread_mass: float = param(0.01, "Re-spread weight", check=Range(0, 1, hi_open=True),
                                 help=("Share of the weight those re-drawn particles hold together (0: no re-"
                                       "spread)."))
    respread_every: int = param(10, "Re-spread every", unit="steps", check=Range(1),
                                help="Steps between two re-spreads.")
    # --- surface filter baseline (§V.2.4, E. 114) ---
    surface_sigma_step: float = param(0.10, "Surface filter: step-length noise", unit="m",
                                      help="Surface filter baseline: step-length noise n_s (§V.2.4, E. 114).")
    surface_sigma_heading_deg: float = param(8.0, "Surface filter: heading noise", unit="°",
                                             help="Surface filter baseline: heading noise n_θ (E. 114).")
    surface_init_sigma: float = param(1.5, "Surface filter: start scatter", unit="m",
                                      help="Surface filter baseline: σ of the initial scatter.")
    surface_heading_offset_deg: float = param(30.0, "Surface filter: compass offset range", unit="°",
                                              check=Range(0, 90),
                                              help=("Surface filter and map model: bound of the magnetometer "
                                                    "offset γ: ±x at the start, γ̄ ± x when drawn fresh (recovery, "
                                                    "augmented MCL)."))
    surface_heading_offset_sigma_deg: float = param(5.0, "Surface filter: compass offset at the start", unit="°",
                                                    check=NON_NEGATIVE,
                                                    help=("Surface filter and map model: γ ~ N(0, σ²) at the start, "
                                                          "clipped to the range above (σθ_PDR(t1), the heading "
                                                          "uncertainty pednav:pdr states)."))
    # --- the replay's "map" model: surface particles with the graph as a prior (docs/filter.md) ---
    graph_prior_sigma: float = param(1.0, "Map model: distance scale to the graph", unit="m", check=POSITIVE,
                                     help=("Map model (walkable polygons and graph): particles move freely inside the"
                                           " walkable polygons, weighted per step by floor + (1 − floor)·exp(−½ "
                                           "(d/σ)²), d their distance to the graph."))
    graph_prior_floor: float = param(0.1, "Map model: weight far off the graph", check=Range(0, 1, lo_open=True),
                                     help=("Map model: the factor a step far off the graph costs at most (1: the "
                                           "graph is ignored, the surface filter)."))

    def extra_checks(self):
        """The checks that relate two fields (see :func:`~pednav.core.parameters.settings`)."""
        return {"k_min": (self.k_min < self.k_max, f"< k_max = {self.k_max!r}"),
                "recovery_slow": (self.recovery_slow <= self.recovery_fast,
                                  f"≤ recovery_fast = {self.recovery_fast!r}")}


#: Parameter → (label with unit, help) for the replay dock and the Processing dialog (one vocabulary).
PARAMETER_HELP = help_table(FilterParams)
