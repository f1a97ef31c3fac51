//! Filters a 35-bone bank many times (for profilers).
fn main() {
    let walk = posewarp::builtin::walk();
    let tracks: Vec<posewarp::Track> = (0..35).map(|i| walk.tracks()[i % 21].clone()).collect();
    let clip = posewarp::Clip::new(tracks).unwrap();
    let m = posewarp::MorphData::from_clip(&clip, posewarp::SampleWindow::default()).unwrap();
    let mut acc = 0.0;
    for _ in 0..200 {
        let bank = posewarp::filter::FilterBank::new(m.signals(), posewarp::filter::EdgeRule::Clamp).unwrap();
        acc += bank.sum(&[1.0; 5]).unwrap().raw()[5];
    }
    println!("{acc}");
}
