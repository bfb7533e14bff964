# Shared by the throughput decks: a free (shrink-wrapped) hex lattice of 2 nx ny particles
# (nx = 200, ny = 100: 40,000) of spacing dp, lead, with a smooth velocity field.
variable        dp index 6.72444e-4
variable        nx index 200
variable        ny index 100
variable        steps index 200
variable        area equal sqrt(3)/2*${dp}^2        # area per particle of the hex lattice
units           si
dimension       2
boundary        sm sm p
lattice         hex ${dp}
region          box block 0 ${nx} 0 ${ny} -0.5 0.5
