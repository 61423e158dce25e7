// The discrete VSS lab's theory (report section 2), equations (1)-(7), and Gao's reaching law.
export default {
  intro: 'In discrete time the control is held over each period T, so the state cannot slide on the surface as in continuous time: the law either reaches it in one step (the equivalent control) or stays in a band around it.',
  equations: [
    {
      title: 'The plant and the surface',
      tex: String.raw`\mathbf{x}_{k+1} = \F{\mathbf{A}}{plant.a}\,\mathbf{x}_k + \F{\mathbf{B}}{plant.b}\,u_k + \mathbf{d}_k, \qquad \sigma_k = \F{\mathbf{S}}{surface.s}\,\mathbf{x}_k`,
      tag: '1)–(2',
      text: 'A and B are the sampled plant (from the continuous one at the period T, or given directly); S sets the sliding surface.',
    },
    {
      title: 'σ one step ahead',
      tex: String.raw`\sigma_{k+1} = (\mathbf{S}\mathbf{B})\left(u_k - u_{eq,k}\right)`,
      tag: '3',
      text: 'The next σ depends on how far u_k is from the equivalent control.',
    },
    {
      title: 'The equivalent control',
      tex: String.raw`u_{eq,k} = -(\mathbf{S}\mathbf{B})^{-1}\mathbf{S}\mathbf{A}\,\mathbf{x}_k`,
      tag: '4',
      text: 'u_k = u_eq,k puts σ at zero in one step (5), with a u as large as σ asks for; a bound on |u| (u_max) spreads the reaching over more steps.',
    },
    {
      title: 'The continuous-time case',
      tex: String.raw`\dot{\mathbf{x}} = \mathbf{A}\mathbf{x} + \mathbf{B}u, \qquad \dot\sigma = (\mathbf{S}\mathbf{B})\left(u - u_{eq}\right), \qquad u = u_{eq} - \F{k}{continuous.k}\operatorname{sgn}\sigma`,
      tag: '6)–(7',
      text: 'In continuous time u_eq alone keeps σ where it is: reaching needs the switching term. The continuous runs beside the discrete ones show both.',
    },
    {
      title: 'Gao\'s reaching law',
      tex: String.raw`\sigma_{k+1} = \left(1 - \F{q}{controller.q}\,\F{T}{period}\right)\sigma_k - \F{\varepsilon}{controller.eps}\,T\operatorname{sgn}\sigma_k`,
      tag: '',
      text: 'Gao, Wang and Homaifa (1995): σ reaches a quasi-sliding band of half-width about εT/(2 − qT) and stays in it. Not numbered in the report.',
    },
    {
      title: 'The continuous design, sampled',
      tex: String.raw`u_k = u_{eq,k} - \F{k}{controller.k}\operatorname{sgn}\sigma_k \quad\text{or}\quad u_{eq,k} - k\operatorname{sat}\!\left(\sigma_k / \F{\phi}{controller.boundary}\right)`,
      tag: '',
      text: 'Held over a period, the sign switches once a step and σ chatters across the surface; the boundary layer φ stops the chattering for a wider band.',
    },
  ],
};
