// The vehicle test bed's theory: the single-track model and the understeer gradient, load
// transfer, the magic formula and FMVSS 126's measures (docs/vehicle-lab.md); the controllers
// on the car: select-low, the ESC's reference, controller II on the yaw, the allocation and the
// sideslip observer (docs/vehicle-control.md).
export default {
  intro: 'The test bed is a twin-track car: four wheels, each with its own load, slip and friction. Its linear limit is the single-track (bicycle) model, whose closed form the lab is checked against.',
  equations: [
    {
      title: 'Slip angles and the single-track model',
      tex: String.raw`\alpha_f = \delta - \beta - \frac{\F{a}{car.a}\,r}{v}, \quad \alpha_r = -\beta + \frac{\F{b}{car.b}\,r}{v}, \qquad m v(\dot\beta + r) = F_{yf} + F_{yr}, \quad I_z \dot r = a F_{yf} - b F_{yr}`,
      tag: '',
      text: 'Rajamani (2012): the tyres push sideways in proportion to their slip angles while they are small, F_y = C α.',
    },
    {
      title: 'The understeer gradient and the steady turn',
      tex: String.raw`K_{us} = \frac{m}{L}\left(\frac{b}{C_f} - \frac{a}{C_r}\right), \qquad r = \frac{v\,\delta}{L + K_{us} v^2}, \qquad v_{crit} = \sqrt{-L / K_{us}}`,
      tag: '',
      text: 'K_us > 0 understeers (the yaw gain peaks at the characteristic speed √(L/K_us)); K_us < 0 oversteers and above the critical speed the straight line is unstable. With linear tyres and no load transfer the lab meets this closed form within 0.1 %.',
    },
    {
      title: 'Load transfer',
      tex: String.raw`\Delta F_{z,x} = \frac{m a_x \F{h}{car.cg_height}}{L}, \qquad \Delta F_{z,y,f} = \frac{m a_y h\,\F{\chi_f}{car.roll_share_front}}{\F{t_f}{car.track_front}}`,
      tag: '',
      text: 'Braking moves load to the front axle; a turn moves it to the outer wheels, shared between the axles by their roll stiffness. A tyre grips in proportion to its load, so the axle that loses more saturates first.',
    },
    {
      title: 'The magic formula',
      tex: String.raw`F = D \sin\!\left(C \arctan\!\left(B x - E\,(B x - \arctan B x)\right)\right), \qquad D = \mu\,\F{p_{dy1}}{car.tyre.mf.p_dy1} F_z, \quad B C D = \F{p_{ky1}}{car.tyre.mf.p_ky1} F_z`,
      tag: '',
      text: 'Pacejka MF 5.2 with CommonRoad\'s coefficients: x is the slip κ (longitudinal) or the slip angle α (lateral); the road scales the peak D, and combined slip weights each force by the other slip.',
    },
    {
      title: 'Split friction',
      tex: String.raw`M_z = \frac{t_f}{2}\left(F_{x,FR} - F_{x,FL}\right) + \frac{t_r}{2}\left(F_{x,RR} - F_{x,RL}\right) + a\,(F_{y,FL} + F_{y,FR}) - b\,(F_{y,RL} + F_{y,RR})`,
      tag: '',
      text: 'Braking harder on one side turns the car toward it; only the side forces of rolling wheels resist, and a locked wheel has none.',
    },
    {
      title: 'FMVSS 126: the sine with dwell',
      tex: String.raw`\delta_{sw} = A_k \sin(2\pi\,\F{f}{manoeuvre.frequency_hz}\,t), \qquad \frac{r(t_{cos} + 1.0)}{r_{peak}} \le 35\,\%, \quad \frac{r(t_{cos} + 1.75)}{r_{peak}} \le 20\,\%, \quad y(t_{bos} + 1.07) \ge 1.83\ \mathrm{m}`,
      tag: '',
      text: 'A 500 ms dwell at the second peak; amplitudes from 1.5 A (A: 0.3 g in a slowly increasing steer) up past 270 deg. The yaw rate must die away after the completion of steer, and the car must move aside at 5 A and more.',
    },
    {
      title: 'Four-wheel ABS on split friction: select-low and the build-up',
      tex: String.raw`P_{RL} = P_{RR} = P\big(\text{the rear wheel that slips more}\big), \qquad P_{high} \le P_{low} + P_d \min\!\left(1, \frac{t - t_0}{\F{T_b}{abs.buildup_s}}\right)`,
      tag: '',
      text: 'Each wheel runs an ABS lab law on its own signals. Select-low brakes the rear axle at what the low-friction wheel takes, so the other rear tyre keeps its side force; the build-up lets the high-friction front wheel lead the low one slowly, so the yaw moment grows at a pace a driver can catch.',
    },
    {
      title: 'The ESC\'s yaw-rate reference',
      tex: String.raw`r_{ref} = \operatorname{clamp}\!\left(\frac{v\,\delta}{L + K_{us} v^2},\ \pm\frac{0.85\,\F{\mu}{esc.mu_ref}\,g}{v}\right) + \F{k_\beta}{esc.beta_gain}\left(b - \operatorname{clamp}(b, \pm\F{\beta_{max}}{esc.beta_max})\right), \quad b = \hat\beta + \F{\tau_\beta}{esc.beta_rate_s}\left(\frac{a_y}{v} - r\right)`,
      tag: '',
      text: 'What the driver asks for, within what the road can give; past the sideslip bound (atan(0.02 μ g) unless set) the reference is pulled back, since a car sliding sideways is not to be turned further. The lead τ_β β′ (the phase plane\'s |β′ + β/τ_β| ≤ β_max/τ_β) wakes the pull while the sideslip is still small but growing; β′ = a_y/v − r is measured, not differentiated.',
    },
    {
      title: 'Controller II on the yaw',
      tex: String.raw`\ddot\psi = \dot r = f(\beta, r) + g\,M_z, \quad e = r - r_{ref}, \quad \sigma = \F{\lambda}{esc.lambda} \textstyle\int e + e, \quad M_z = u_a - \frac{\F{\mu}{esc.mu}}{g_{lower}}\sigma - k_s\sigma, \quad \sigma^2 \le e^{-2\mu t}\sigma_0^2 + \frac{\sum\varepsilon}{\mu}`,
      tag: '(44), (50)',
      text: 'The report\'s form with f (the tyres\' moment: cornering stiffness and friction unknown) and g (1/I_z times how much of the asked moment the braked tyres make) both learnt by the tracking lab\'s fuzzy system, RBF or self-organising network. Theorem 2\'s bound holds while the moment asked is made: not past M_max, nor below the intervention threshold.',
    },
    {
      title: 'The allocation',
      tex: String.raw`M_z\,r < 0 \Rightarrow \text{outer front}, \qquad M_z\,r > 0 \Rightarrow \text{inner rear}, \qquad P = \frac{|M_z|\,R}{(t/2)\,K_b} \le P_{max}`,
      tag: '',
      text: 'Against oversteer the outer front wheel is braked, against understeer the inner rear one (production units do the same); past P_max the other wheel of that side takes the rest, and each wheel\'s ABS keeps the slip.',
    },
    {
      title: 'The sideslip observer',
      tex: String.raw`\dot{\hat v}_y = a_y - r v - k\,w\,\operatorname{sat}\!\left(\frac{a_y - \hat a_y(\hat v_y)}{\phi}\right), \quad \hat a_y = \frac{C_f \hat\alpha_f + C_r \hat\alpha_r}{m}, \quad w = \max\!\left(0, 1 - \frac{|a_y|}{s\,\mu g}\right)`,
      tag: '',
      text: 'The kinematic relation drifts with the accelerometer\'s bias; the sliding-mode term pulls it toward the linear single-track model\'s prediction, faded out near the friction limit where that model no longer holds.',
    },
  ],
};
