# Fuzz finding: a torsion cable with poisson_ratio but neither E nor a radius (its diameter key
# misspelt), EA and EI given: the GJ / EI plausibility check built the section from E = 0 and
# threw std::invalid_argument instead of the missing-key errors.
cables:
  - name: soft
    length: 1200
    diamet:er: 12
    axial_stiffness: 2.0e4
    bending_stiffness: 0.02
    poisson_ratio: 0.3
    attachments: [{position: [0, 100, 1000], tangent: [1, 0, 0]}, {position: [1000, 100, 1000]}]
