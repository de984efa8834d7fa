# joints.mortise_tenon: the end of one part enters a closed mortise in the other.
rif_add_plugin(KIND joints NAME mortise_tenon SOURCES mortise_tenon.cpp)
