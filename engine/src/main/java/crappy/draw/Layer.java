package crappy.draw;

/** The things debug drawing can show, each switched on or off by {@link DebugDraw#shows(Layer)}. */
public enum Layer {
    /** Outlines of circles, polygons, edges and lines. */
    SHAPES,
    /** Axis-aligned bounding boxes (white). */
    AABBS,
    /** The solid-face normal at the middle of every edge (grey). */
    EDGE_NORMALS,
    /** A line from each moving body's centre of mass along its velocity (red). */
    VELOCITIES,
    /** A line from each body's centre of mass along its local +y, "up" (blue). */
    ORIENTATIONS,
    /** The incircle of every polygon. */
    INCIRCLES,
    /** Connectors, hued by stretch (see {@link ConnectorHue}). */
    CONNECTORS,
    /** Joints (orange): a rod between a distance joint's anchors, a ring at a hinge, a square at a weld. */
    JOINTS
}
