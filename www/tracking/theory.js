// The tracking lab's theory (report section 4): the equations as the report writes them, with
// its numbers; \F{symbol}{path} ties a symbol to the parameter panel's field `path`.
export default {
  intro: 'An uncertain plant of order n is made to follow x_d. The error e = x − x_d is pushed onto a sliding surface σ = 0, on which it decays; a fuzzy (or neural) system learns the unknown f (and g), and a robust term covers what it has not learned and the disturbance.',
  equations: [
    {
      title: 'The plant',
      tex: String.raw`x^{(n)} = f(\mathbf{x}) + g(\mathbf{x})\,u + \eta, \qquad |\eta| \le \F{d}{controller.d}`,
      tag: '9)–(10',
      text: 'f and g are unknown (g is known to controller I). η is a bounded disturbance; only its bound d enters the design.',
    },
    {
      title: 'The electric drive of Examples 1 and 2',
      tex: String.raw`\ddot{x} = -\frac{5}{\F{J}{plant.j}} \arctan(5\dot{x}) + \frac{\F{c_T}{plant.c_t}}{\F{J}{plant.j}}\,u`,
      tag: '51',
      text: 'The friction term is f, the torque constant over the inertia is g = 100.',
    },
    {
      title: 'The sliding surface',
      tex: String.raw`\sigma = \mathbf{s}\,\mathbf{e} = e^{(n-1)} + \dots + \F{s_1}{controller.s.0}\, e, \qquad \mathbf{k} = [0\;\; s_1 \;\cdots\; s_{n-1}]^T`,
      tag: '',
      text: 'On σ = 0 the error obeys a stable linear equation: for n = 2, e decays as e^(−s₁t). A larger s₁ is a faster surface.',
    },
    {
      title: 'The fuzzy system',
      tex: String.raw`\hat f(\mathbf{x}) = \boldsymbol{\theta}^T \boldsymbol{\xi}(\mathbf{x}), \qquad \xi_l = \frac{\prod_j \mu_{F_j^l}(x_j)}{\sum_{l}\prod_j \mu_{F_j^l}(x_j)}`,
      tag: '11)–(13',
      text: 'Each rule l has a parameter θ_l; ξ_l is how strongly the rule fires. The estimate is linear in θ, which is what the adaptive law adjusts.',
    },
    {
      title: 'The projection',
      tex: String.raw`\dot\theta_i = \operatorname{Proj}(\alpha_i) = \begin{cases} 0 & \theta_i = \F{\underline\theta_i}{controller.theta_f_bounds.0},\ \alpha_i < 0 \\ 0 & \theta_i = \F{\bar\theta_i}{controller.theta_f_bounds.1},\ \alpha_i > 0 \\ \alpha_i & \text{otherwise} \end{cases}`,
      tag: '14)–(16',
      text: 'The parameters stay in their box [θ lower, θ upper]: a rate that would leave it is set to zero on the edge. This keeps θ bounded whatever the disturbance.',
    },
    {
      title: 'The ideal law',
      tex: String.raw`u^* = \frac{1}{g}\left(-f - \F{\mu}{controller.mu}\,\sigma + x_d^{(n)} - \mathbf{k}^T\mathbf{e}\right)`,
      tag: '17',
      text: 'With f and g known, V = σ²/2 gives V̇ = −μσ²: σ decays at the rate μ. The fuzzy laws replace f by its estimate.',
    },
    {
      title: 'Controller I (g known)',
      tex: String.raw`u = \frac{1}{g}\left(-\boldsymbol{\theta}_f^T\boldsymbol{\xi}_f - \mu\sigma + x_d^{(n)} - \mathbf{k}^T\mathbf{e} + u_s\right), \qquad \dot{\boldsymbol{\theta}}_f = \operatorname{Proj}\left(\F{\gamma_f}{controller.gamma_f}\,\sigma\,\boldsymbol{\xi}_f\right)`,
      tag: '25), (27',
      text: 'The adaptation gain γ_f sets how fast θ_f learns; the robust term u_s covers the rest.',
    },
    {
      title: 'Its robust term',
      tex: String.raw`u_s = -k_s\sigma, \qquad k_s \ge \frac{\F{d_f}{controller.d_f}^2}{4\F{\epsilon_1}{controller.eps1}} + \frac{h^2}{4\F{\epsilon_2}{controller.eps2}} + \frac{d^2}{4\F{\epsilon_3}{controller.eps3}}, \quad h = \|\boldsymbol{\xi}_f\|\,\|\bar{\boldsymbol{\theta}}_f - \underline{\boldsymbol{\theta}}_f\|`,
      tag: '32)–(33',
      text: 'd_f bounds the best fuzzy approximation\'s error; each ε_i is the share of the attenuation level ε = ε₁ + ε₂ + ε₃ given to one source of error. Smaller ε, larger gain.',
    },
    {
      title: 'Controller II (g unknown)',
      tex: String.raw`u = \underbrace{\frac{-\boldsymbol{\theta}_f^T\boldsymbol{\xi}_f + x_d^{(n)} - \mathbf{k}^T\mathbf{e}}{\boldsymbol{\theta}_g^T\boldsymbol{\xi}_g}}_{u_a} - \frac{\mu\sigma}{\F{\underline{g}}{controller.g_lower}} + u_s, \qquad \dot{\boldsymbol{\theta}}_g = \operatorname{Proj}\left(\F{\gamma_g}{controller.gamma_g}\,\sigma\,\boldsymbol{\xi}_g u_a\right)`,
      tag: '42), (44), (48',
      text: 'g is estimated by a second fuzzy system; its box must keep θ_gᵀξ_g above g lower, so the division is safe.',
    },
    {
      title: 'Its robust gain',
      tex: String.raw`k_s \ge \frac{1}{\underline g}\left(\frac{d_f^2 + u_a^2 \F{d_g}{controller.d_g}^2}{2\epsilon_1} + \frac{h_f^2}{4\epsilon_2} + \frac{h_g^2}{4\epsilon_3} + \frac{d^2}{4\F{\epsilon_4}{controller.eps4}}\right)`,
      tag: '50',
      text: 'The same trade-off with four shares; h_g grows with |u_a|, so the gain is largest where the law asks for much.',
    },
    {
      title: 'Theorem 1 and 2: the bound',
      tex: String.raw`\sigma^2(t) \le e^{-2\mu t}\,\sigma^2(0) + \frac{\epsilon}{\mu}`,
      tag: '31), (49',
      text: 'σ enters a band of width √(ε/μ) at the rate μ; the σ chart draws this envelope. With η = 0 and f exactly θ*ᵀξ, e → 0 (part ii).',
    },
  ],
};
