# joints.dowel: genderless pegs across a contact, pulled apart along the normal.
rif_add_plugin(KIND joints NAME dowel SOURCES dowel.cpp)
