//! The four flank profiles of a gear pair and their mesh excitations (docs/model.md §5).

use super::{FractalProfile, Phases, SplitMix64, SurfaceError, SurfaceSpec};

/// The four W–M flank profiles of a pair (pinion/gear × drive/coast), or smooth flanks.
///
/// All profiles are functions of the same contact position s (m) along the line of action.
/// Drive flanks give the static transmission error e(s) = z_p(s) + z_g(s) (m); coast flanks give
/// the fractal coast clearance b(s) = b0 + [max z_p − z_p(s)] + [max z_g − z_g(s)] (m). The mesh
/// uses each on its own side of the dead zone only (see [`crate::mesh`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ToothSurfaces {
    flanks: Option<Box<[FractalProfile; 4]>>,
}

/// Index of each flank in the seed sequence and storage.
const PINION_DRIVE: usize = 0;
const GEAR_DRIVE: usize = 1;
const PINION_COAST: usize = 2;
const GEAR_COAST: usize = 3;

/// A profile's error on the `flank` ("drive", "coast") of `gear` ("pinion", "gear"): the gear's
/// own fields named as its variables (`pinion.Ra`), the flank said in a combination's message.
fn on_flank(e: SurfaceError, gear: &str, flank: &str) -> SurfaceError {
    let own = |name: &str| {
        if name.contains('.') || name == "sampling_length" {
            name.to_string()
        } else {
            format!("{gear}.{name}")
        }
    };
    match e {
        SurfaceError::Range(mut r) => {
            r.name = own(&r.name);
            SurfaceError::Range(r)
        }
        SurfaceError::Combination {
            parameter,
            value,
            with,
            message,
        } => SurfaceError::Combination {
            parameter: own(&parameter),
            value,
            with,
            message: format!("{gear} {flank} flank: {message}"),
        },
    }
}

impl ToothSurfaces {
    /// Smooth flanks: e(s) = 0 and b(s) = b0 everywhere.
    pub fn smooth() -> Self {
        Self { flanks: None }
    }

    /// Rough flanks from a pinion spec and a gear spec (each used for its drive and coast flank).
    ///
    /// The specs' own `phases` are replaced by `phases`: `Deterministic` gives φ_n = 0 on all four
    /// flanks; `Seeded(seed)` draws four sub-seeds from SplitMix64(seed) in the order pinion drive,
    /// gear drive, pinion coast, gear coast, so the four profiles have independent phases and the
    /// same seed reproduces all four bit for bit.
    pub fn new(
        pinion: &SurfaceSpec,
        gear: &SurfaceSpec,
        phases: Phases,
    ) -> Result<Self, SurfaceError> {
        let mut seeds = SplitMix64::new(match phases {
            Phases::Seeded(seed) => seed,
            Phases::Deterministic => 0,
        });
        // A spec equal to one already built (deterministic phases, equal Ra) reuses its profile:
        // the construction is deterministic, so the clone is the same profile bit for bit.
        let mut built: Vec<(SurfaceSpec, FractalProfile)> = Vec::with_capacity(4);
        let mut build = |spec: &SurfaceSpec, gear: &str, flank: &str| {
            let phases = match phases {
                Phases::Seeded(_) => Phases::Seeded(seeds.next_u64()),
                Phases::Deterministic => Phases::Deterministic,
            };
            let spec = SurfaceSpec {
                phases,
                ..spec.clone()
            };
            if let Some((_, p)) = built.iter().find(|(s, _)| *s == spec) {
                return Ok(p.clone());
            }
            let p = FractalProfile::new(&spec).map_err(|e| on_flank(e, gear, flank))?;
            built.push((spec, p.clone()));
            Ok::<_, SurfaceError>(p)
        };
        let pd = build(pinion, "pinion", "drive")?;
        let gd = build(gear, "gear", "drive")?;
        let pc = build(pinion, "pinion", "coast")?;
        let gc = build(gear, "gear", "coast")?;
        Ok(Self {
            flanks: Some(Box::new([pd, gd, pc, gc])),
        })
    }

    /// True for smooth flanks (no roughness excitation).
    pub fn is_smooth(&self) -> bool {
        self.flanks.is_none()
    }

    /// Static transmission error from roughness, e(s) = z_p,drive(s) + z_g,drive(s) (m).
    pub fn ste(&self, s: f64) -> f64 {
        self.flanks
            .as_ref()
            .map_or(0.0, |f| f[PINION_DRIVE].height(s) + f[GEAR_DRIVE].height(s))
    }

    /// de/ds (dimensionless): the STE rate is e'(t) = (de/ds)·(ds/dt).
    pub fn ste_slope(&self, s: f64) -> f64 {
        self.flanks
            .as_ref()
            .map_or(0.0, |f| f[PINION_DRIVE].slope(s) + f[GEAR_DRIVE].slope(s))
    }

    /// Fractal backlash b(s) = b0 + [max z_p − z_p(s)] + [max z_g − z_g(s)] on the coast flanks
    /// (m), b0 (m) the clearance between the highest asperities. Each bracket is floored at 0, so
    /// b ≥ b0 also for s outside the sampled length [0, L].
    pub fn backlash(&self, b0: f64, s: f64) -> f64 {
        self.flanks.as_ref().map_or(b0, |f| {
            let gap = |p: &FractalProfile| (p.max_height() - p.height(s)).max(0.0);
            b0 + gap(&f[PINION_COAST]) + gap(&f[GEAR_COAST])
        })
    }

    /// The four profiles in the order pinion drive, gear drive, pinion coast, gear coast (None
    /// for smooth flanks).
    pub fn profiles(&self) -> Option<&[FractalProfile; 4]> {
        self.flanks.as_deref()
    }

    /// Pinion drive-flank profile z_p (None for smooth flanks).
    pub fn pinion_drive(&self) -> Option<&FractalProfile> {
        self.flanks.as_ref().map(|f| &f[PINION_DRIVE])
    }

    /// Gear drive-flank profile z_g (None for smooth flanks).
    pub fn gear_drive(&self) -> Option<&FractalProfile> {
        self.flanks.as_ref().map(|f| &f[GEAR_DRIVE])
    }

    /// Pinion coast-flank profile (None for smooth flanks).
    pub fn pinion_coast(&self) -> Option<&FractalProfile> {
        self.flanks.as_ref().map(|f| &f[PINION_COAST])
    }

    /// Gear coast-flank profile (None for smooth flanks).
    pub fn gear_coast(&self) -> Option<&FractalProfile> {
        self.flanks.as_ref().map(|f| &f[GEAR_COAST])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const UM: f64 = 1e-6;

    fn spec(ra: f64) -> SurfaceSpec {
        SurfaceSpec::from_ra(ra, 2e-3, 20.0 * UM, Phases::Deterministic)
    }

    #[test]
    fn smooth_flanks_give_no_excitation() {
        let t = ToothSurfaces::smooth();
        assert!(t.is_smooth() && t.pinion_drive().is_none());
        for s in [0.0, 1e-4, 3e-3] {
            assert_eq!(t.ste(s), 0.0);
            assert_eq!(t.ste_slope(s), 0.0);
            assert_eq!(t.backlash(40.0 * UM, s), 40.0 * UM);
        }
    }

    #[test]
    fn ste_and_backlash_follow_the_flank_profiles() {
        let (b0, n) = (50.0 * UM, 4001);
        let t = ToothSurfaces::new(&spec(0.8 * UM), &spec(1.6 * UM), Phases::Seeded(99)).unwrap();
        let [pd, gd, pc, gc] = [
            t.pinion_drive(),
            t.gear_drive(),
            t.pinion_coast(),
            t.gear_coast(),
        ]
        .map(Option::unwrap);
        assert!((gd.ra() / pd.ra() - 2.0).abs() < 1e-9 && (gc.ra() / pc.ra() - 2.0).abs() < 1e-9);
        let (mut min_b, mut max_b): (f64, f64) = (f64::MAX, 0.0);
        for k in 0..n {
            let s = 2e-3 * k as f64 / (n - 1) as f64;
            assert_eq!(t.ste(s), pd.height(s) + gd.height(s));
            let b = t.backlash(b0, s);
            assert!(
                (b - (b0 + pc.max_height() - pc.height(s) + gc.max_height() - gc.height(s))).abs()
                    < 1e-6 * UM
            );
            min_b = min_b.min(b);
            max_b = max_b.max(b);
        }
        // b never closes below b0 and swings by several Ra.
        assert!(min_b >= b0, "{min_b}");
        assert!(max_b - b0 > 3.0 * UM, "{max_b}");
    }

    #[test]
    fn four_flanks_have_independent_reproducible_phases() {
        let a = ToothSurfaces::new(&spec(UM), &spec(UM), Phases::Seeded(3)).unwrap();
        let b = ToothSurfaces::new(&spec(UM), &spec(UM), Phases::Seeded(3)).unwrap();
        assert_eq!(a, b);
        let f = [
            a.pinion_drive(),
            a.gear_drive(),
            a.pinion_coast(),
            a.gear_coast(),
        ]
        .map(Option::unwrap);
        for i in 0..4 {
            for j in i + 1..4 {
                assert_ne!(
                    f[i].harmonics()[0].phase,
                    f[j].harmonics()[0].phase,
                    "{i} {j}"
                );
            }
        }
        // Deterministic: identical pinion and gear flanks with the highest asperity at s = 0.
        let d = ToothSurfaces::new(&spec(UM), &spec(UM), Phases::Deterministic).unwrap();
        assert_eq!(d.pinion_drive(), d.gear_coast());
        assert!((d.backlash(10.0 * UM, 0.0) - 10.0 * UM).abs() < 1e-18);
        assert!((d.ste(0.0) - 2.0 * d.pinion_drive().unwrap().max_height()).abs() < 1e-18);
    }

    #[test]
    fn errors_name_the_flank() {
        let bad = SurfaceSpec {
            ra: -1.0,
            ..spec(UM)
        };
        let err = ToothSurfaces::new(&spec(UM), &bad, Phases::Seeded(1)).unwrap_err();
        let SurfaceError::Range(e) = &err else {
            panic!("{err}")
        };
        assert_eq!((e.name.as_str(), e.value), ("gear.Ra", -1.0));
        assert_eq!(
            err.to_string(),
            "gear.Ra = -1: out of range, allowed [0.00000001, 0.00005] m"
        );
    }
}
