mod perform_support;
use perform_support::*;
use signloom::avatar::default_avatar;
use signloom::synth::perform::perform;
#[test]
fn zz() {
    let avatar = default_avatar();
    let gloss = std::env::var("ZZ_GLOSS").unwrap_or("JARIG".into());
    let times: Vec<f32> = std::env::var("ZZ_TIMES")
        .unwrap_or("0.9,1.17,1.43".into())
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    let a = perform(&avatar, &ngt(&gloss), &still());
    for t in times {
        let at = joints_at(&avatar, &a, t);
        let f = |n: &str| {
            let v = at(n);
            format!("({:+.3} {:+.3} {:+.3})", v.x, v.y, v.z)
        };
        println!(
            "t={t:.2} L sh {} el {} wr {} | R sh {} el {} wr {}",
            f("l_shoulder"),
            f("l_elbow"),
            f("l_radiocarpal"),
            f("r_shoulder"),
            f("r_elbow"),
            f("r_radiocarpal")
        );
    }
}
