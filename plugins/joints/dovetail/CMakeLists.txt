# joints.dovetail: a stopped sliding dovetail, tail on A, socket in B.
rif_add_plugin(KIND joints NAME dovetail SOURCES dovetail.cpp)
