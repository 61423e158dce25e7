// The ABS lab's theory (report section 3): slip (8) and the models and laws around it; the
// report numbers only (8), the rest are the standard forms with their sources.
export default {
  intro: 'A braking wheel transmits the most force at a slip of 0.1 to 0.3; beyond the peak the force falls and the wheel locks. An ABS modulates the brake pressure to hold the slip near the peak of the road\'s μ-slip curve.',
  equations: [
    {
      title: 'Slip',
      tex: String.raw`\lambda = \frac{v - \omega \F{R_w}{vehicle.wheel_radius}}{v}`,
      tag: '8',
      text: '0 when the wheel rolls freely, 1 when it is locked.',
    },
    {
      title: 'The quarter car',
      tex: String.raw`\F{m}{vehicle.mass}\,\dot v = -\mu(\lambda)\,N - F_{\text{drag}} - F_{\text{roll}}, \qquad \F{J_w}{vehicle.wheel_inertia}\,\dot\omega = \mu(\lambda)\,N R_w - K_b P`,
      tag: '',
      text: 'The road pushes the car back and spins the wheel up; the brake torque K_b P slows the wheel. Not numbered in the report.',
    },
    {
      title: 'The μ-slip curve (Burckhardt)',
      tex: String.raw`\mu(\lambda) = c_1\left(1 - e^{-c_2\lambda}\right) - c_3\lambda`,
      tag: '',
      text: 'Each built-in surface is a table of this form (docs/references.md); its peak sets the ideal stop.',
    },
    {
      title: 'The brake line',
      tex: String.raw`\F{\tau}{brake.lag}\,\dot P + P = P_{\text{cmd}}\left(t - \F{T_d}{brake.delay}\right)`,
      tag: '',
      text: 'A hydraulic lag τ and a transport delay T_d: the report\'s finding is that the delay ruins the fuzzy ABS. The predictor runs the wheel model over T_d to answer it.',
    },
    {
      title: 'Sliding-mode slip control [24], [13]',
      tex: String.raw`s = \lambda - \F{\lambda^*}{controller.target_slip}, \qquad \dot s = -\F{k}{controller.smc_gain}\,\operatorname{sat}\!\left(s / \F{\phi}{controller.smc_boundary}\right)`,
      tag: '',
      text: 'The brake torque that makes the slip error obey this: the equivalent control holds the slip, the switching term steers it, the boundary layer φ trades chattering for a small steady error.',
    },
    {
      title: 'The ideal stop',
      tex: String.raw`d_{\text{ideal}} = \int_0^{t_s} v\,dt \quad\text{with}\quad m\dot v = -\mu_{\max} N - F_{\text{drag}} - F_{\text{roll}}`,
      tag: '',
      text: 'The stop at peak friction with the same resistances and grade, so no run beats it; the summary\'s ratio to ideal divides by it.',
    },
  ],
};
