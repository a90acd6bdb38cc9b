package crappy.dynamics;

/** What a {@link Joint} holds (docs/joints.md). */
public enum JointKind {
    /** A hinge: the two anchors stay together, the bodies turn freely (within limits, under a motor). */
    REVOLUTE,
    /** A rod: the anchors stay at a fixed distance, rigidly or as a damped spring. */
    DISTANCE,
    /** The anchors stay together and the relative angle stays fixed: the bodies move as one. */
    WELD
}
