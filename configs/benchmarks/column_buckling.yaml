# An Euler column loaded to 1.5 times its buckling load: a rod (L = 1 m, EI = 1 N m^2,
# EA = 1e6 N) clamped at its foot, pointing up, with a downward force at its free top and a
# sideways imperfection of 1e-6 of it. The load ramps in the default five weight steps with
# default solver settings. Past P_E = pi^2 EI / (4 L^2) = 2.4674 N the straight column is
# unstable; the solver follows the path, finds the bifurcation from the tangent's inertia and
# switches to the buckled branch the imperfection leans to. The summary names the critical
# point; the top ends 0.7886 m to the side (+x) and 0.3636 m up (the elliptic-integral
# elastica: L sqrt(P/EI) = K(k), k = sin(alpha/2)). `wiresim verify e1` checks the same column.
name: Euler column at 1.5 P_E
cables:
  - name: column
    length: 1.0
    radius: 0.002
    axial_stiffness: 1.0e6
    bending_stiffness: 1.0
    weight_per_length: 0
    elements: 32
    attachments:
      - {name: foot, position: [0, 0, 0], tangent: [0, 0, 1]}
    loads:
      point:
        - {s: 1.0, force: [3.7011016504085094e-06, 0, -3.7011016504085094]}
render:
  views: [front]
