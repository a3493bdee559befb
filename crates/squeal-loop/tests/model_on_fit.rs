//! A case's model made from the rail's fit alone (`Study::model_on_fit`, what the time domain
//! steps before the rail table is built) is the study's model bit for bit in everything it
//! has, and refuses what needs the table; the study made from a fit first
//! (`Study::with_rail_fit`) is `Study::new`'s.

mod common;
use common::*;
use num_complex::Complex64 as C;
use serde_json::json;
use squeal_loop::Study;

/// [`uncertain`]'s wheel and contacts on a fixed continuous track.
fn elastic() -> squeal_loop::scenario::Scenario {
    let mut s = uncertain();
    s["track"] = json!({ "model": "continuous" });
    load(&s)
}

#[test]
fn the_model_on_the_fit_is_the_studys_without_the_table() {
    let s = elastic();
    let (input, _) = s.nominal().unwrap();
    let fit = Study::fit_rail(&s).unwrap();
    assert!(fit.is_some(), "a fixed elastic track has a fit");
    let study = Study::new(&s).unwrap();
    let with_table = study.model(&input).unwrap();
    let on_fit = Study::model_on_fit(&s, fit.as_ref(), &input).unwrap();
    // The fit made alone is the study's (its report and its mobility, bit for bit).
    assert_eq!(
        fit.as_ref().unwrap().report(),
        study.rail_fit().unwrap().report()
    );
    assert!(!on_fit.rigid_rail() && on_fit.continues_off_axis());
    assert_eq!(on_fit.selectors(), with_table.selectors());
    assert_eq!(on_fit.dropped(), with_table.dropped());
    assert_eq!(on_fit.active().len(), with_table.active().len());
    for (a, b) in on_fit.active().iter().zip(with_table.active()) {
        assert_eq!(a.index, b.index);
        // Debug prints each f64 exactly: the same text is the same bits.
        let kh = |c: &squeal_loop::ActiveContact| {
            format!("{:?} {:?}", c.linearisation.k, c.linearisation.h)
        };
        assert_eq!(kh(a), kh(b));
    }
    assert_eq!(
        on_fit.wheel().modes().len(),
        with_table.wheel().modes().len()
    );
    // Off the axis the rail is its fit in both: the same bits.
    let mut g_fit = squeal_loop::SmallMat::default();
    let mut g_table = squeal_loop::SmallMat::default();
    for s in [
        C::new(-20.0, 2.0 * std::f64::consts::PI * 1400.0),
        C::new(5.0, 9000.0),
    ] {
        let n = on_fit.open_loop_g_at(s, &mut g_fit).unwrap();
        assert_eq!(n, with_table.open_loop_g_at(s, &mut g_table).unwrap());
        assert_eq!(format!("{g_fit:?}"), format!("{g_table:?}"));
    }
    // On the axis the table is needed: an error naming the track, not a rigid rail's G.
    let e = on_fit
        .mobility(2.0 * std::f64::consts::PI * 1400.0)
        .unwrap_err();
    assert!(e.to_string().starts_with("track: "), "{e}");
    assert!(
        with_table
            .mobility(2.0 * std::f64::consts::PI * 1400.0)
            .is_ok()
    );
}

#[test]
fn the_study_from_a_fit_first_is_the_studys() {
    let s = elastic();
    let study = Study::new(&s).unwrap();
    let later = Study::with_rail_fit(&s, Study::fit_rail(&s).unwrap()).unwrap();
    let (a, b) = (study.rail().unwrap(), later.rail().unwrap());
    for f in [200.0, 1400.0, 4321.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        assert_eq!(a.eval(w).unwrap(), b.eval(w).unwrap(), "{f} Hz");
    }
    let (input, _) = s.nominal().unwrap();
    let f = s.file.frequency_hz;
    let one = squeal_loop::analyse(&study.model(&input).unwrap(), f.min, f.max, &s.analysis);
    let two = squeal_loop::analyse(&later.model(&input).unwrap(), f.min, f.max, &s.analysis);
    assert_eq!(format!("{:?}", one.unwrap()), format!("{:?}", two.unwrap()));
}

#[test]
fn a_rigid_track_gives_a_rigid_model_and_a_drawn_track_is_refused() {
    let s = load(&uncertain());
    let (input, _) = s.nominal().unwrap();
    assert!(Study::fit_rail(&s).unwrap().is_none());
    let m = Study::model_on_fit(&s, None, &input).unwrap();
    assert!(m.rigid_rail());
    let study = Study::new(&s).unwrap();
    let w = 2.0 * std::f64::consts::PI * 1400.0;
    assert_eq!(
        m.mobility(w).unwrap(),
        study.model(&input).unwrap().mobility(w).unwrap()
    );
    let mut drawn = uncertain();
    drawn["track"] = json!({ "model": "continuous",
        "pad": { "loss_factor": { "U": [0.15, 0.35] } } });
    let d = load(&drawn);
    let (input, _) = d.nominal().unwrap();
    assert!(Study::fit_rail(&d).unwrap().is_none());
    let e = Study::model_on_fit(&d, None, &input).err().unwrap();
    assert!(e.to_string().starts_with("track: "), "{e}");
}
