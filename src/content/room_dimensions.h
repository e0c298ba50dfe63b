// The room and the corridor's measures (metres), shared by the room's geometry and the light
// table (the lamps hang from these ceilings).
#pragma once

const float ROOM_HALF = 4.0f, ROOM_H = 4.0f; // room: x, z in [-ROOM_HALF, ROOM_HALF]
// The corridor opens at z = ROOM_HALF and runs to CORRIDOR_END.
const float CORRIDOR_HALF_W = 1.25f, CORRIDOR_H = 3.0f, CORRIDOR_END = 54.0f;
