# Shared by in.packing and in.packing-free: a periodic hex packing of 2 nx ny
# lead disks of 61 SPH particles (nx = ny = 14: 392 disks, 23,912 particles),
# centres 0.2% closer than touching, so that every disk presses on six others.
variable        nx index 14
variable        ny index 14
variable        steps index 200
variable        R equal 3.026e-3
variable        dp equal ${R}/4.5
units           si
dimension       2
boundary        p p p
atom_style      sphgran
lattice         hex $(2*v_R*0.998)
region          box block 0 ${nx} 0 ${ny} -0.5 0.5
create_box      1 box
molecule        disk ../../examples/disks/disk61.mol
create_atoms    0 box mol disk 4711
variable        pair_options index ""            # pair_style sphgran/elastic keywords
pair_style      sphgran/elastic ${pair_options}
pair_coeff      1 1 ../../potentials/lead.sphgran h $(1.5*v_dp) dp ${dp}
neighbor        $(0.3*v_dp) bin
timestep        1e-7
fix             int all sphgran/integrate
