// The vehicle test bed's theory: the single-track model and the understeer gradient, load
// transfer, the magic formula and FMVSS 126's measures (docs/vehicle-lab.md).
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
  ],
};
