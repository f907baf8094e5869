"""Steps 7a-7b (thesis §4.3.2-4.3.3): partially observed rooms and rooms from frontiers.

§4.3.2: a room is partial when at least one of its faces gets a frontier from Algorithm 5;
its frontier is the one with most points in its partial faces.
§4.3.3: faces outside every room (external faces, sliver faces) that Algorithm 5 ties to the
room's frontier and that touch the room across an edge that is not an observed wall are added
to it, repeatedly, so a frontier spread over several faces ends in one room. Then (an addition
to the thesis, which skips rooms that are not partial here) a fully observed room that touches
a frontier face across an open edge takes it and becomes partial with that frontier: no wall
separates them, so the frontier shows the room is not fully observed. The remaining
frontier faces become new partial rooms; adjacent ones with the same frontier form one room
(the thesis makes one room per face, which splits a single unseen room into slivers).
"""
import numpy as np

from .room import Room


def identify_partial_rooms(rooms, face_front, counts):
    for room in rooms:
        pf = [f for f in room.faces if face_front[f] >= 0]
        if pf:
            room.partial = True
            room.frontier = int(np.argmax(counts.totals_in(pf)))


def extend_with_frontier_faces(rooms, face_front, graph, eps):
    owner = {}
    for ri, room in enumerate(rooms):
        for f in room.faces:
            owner[f] = ri
    def grow(ri, room):
        stack = list(room.faces)
        while stack:
            f = stack.pop()
            for g in graph.open_neighbours(f, eps):
                if g not in owner and face_front[g] == room.frontier:
                    owner[g] = ri
                    room.faces.add(g)
                    stack.append(g)

    for ri, room in enumerate(rooms):
        if room.partial:
            grow(ri, room)
    for ri, room in enumerate(rooms):
        if room.partial:
            continue
        touching = [g for f in room.faces for g in graph.open_neighbours(f, eps)
                    if g not in owner and face_front[g] >= 0]
        if touching:
            room.partial = True
            room.frontier = int(np.bincount(face_front[touching]).argmax())
            grow(ri, room)
    # Remaining frontier faces: new rooms, one per connected group with the same frontier.
    for f in np.flatnonzero(face_front >= 0).tolist():
        if f in owner:
            continue
        k = int(face_front[f])
        ri = len(rooms)
        group = {f}
        owner[f] = ri
        stack = [f]
        while stack:
            a = stack.pop()
            for g in graph.open_neighbours(a, eps):
                if g not in owner and face_front[g] == k:
                    owner[g] = ri
                    group.add(g)
                    stack.append(g)
        rooms.append(Room(faces=group, partial=True, frontier=k, from_frontier=True))
    return rooms
