//! The shaft's equations of motion, integrated exactly over a step with the inputs held.

/// e^{At} for A = [[0, −1], [k/J, −c/J]], as rows: e^{st} [C(t) I + S(t) (A − s I)] with
/// s = −c/2J and the eigenvalues s ± q (Cayley–Hamilton); the overdamped case is written with
/// the two decaying exponentials so that nothing overflows.
pub fn propagator(k: f64, c: f64, j: f64, t: f64) -> [[f64; 2]; 2] {
    let s = -c / (2.0 * j);
    let q2 = s * s - k / j;
    let x = q2 * t * t;
    // (e^{st} C, e^{st} S)
    let (ec, es) = if x.abs() < 1e-8 {
        let e = libm::exp(s * t);
        (e * (1.0 + x / 2.0), e * t * (1.0 + x / 6.0))
    } else if q2 > 0.0 {
        let q = q2.sqrt();
        let (e1, e2) = (libm::exp((s + q) * t), libm::exp((s - q) * t));
        ((e1 + e2) / 2.0, (e1 - e2) / (2.0 * q))
    } else {
        let (w, e) = ((-q2).sqrt(), libm::exp(s * t));
        (e * libm::cos(w * t), e * libm::sin(w * t) / w)
    };
    let a = [[-s, -1.0], [k / j, -c / j - s]];
    [
        [ec + es * a[0][0], es * a[0][1]],
        [es * a[1][0], ec + es * a[1][1]],
    ]
}
