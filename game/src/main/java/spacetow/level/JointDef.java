package spacetow.level;

import crappy.math.Vec2;

/**
 * A joint between two named bodies of a scene ({@code docs/scene-format.md#joint}). Which fields
 * mean something depends on the kind: a revolute joint and a weld have a world {@code anchor}; a
 * distance joint has local {@code anchorA}, {@code anchorB}, a {@code length} (NaN: the anchors'
 * distance when it is created), and {@code frequency} 0 for a rigid rod or the spring's frequency.
 */
public record JointDef(Kind kind, String bodyA, String bodyB, Vec2 anchor, Vec2 anchorA, Vec2 anchorB,
        boolean limited, double lowerAngle, double upperAngle, boolean motor, double motorSpeed,
        double maxMotorTorque, double length, double frequency, double dampingRatio, boolean collide) {

    /** The kinds as files write them. */
    public enum Kind {
        REVOLUTE("revolute"), DISTANCE("distance"), WELD("weld");

        private final String fileName;

        Kind(String fileName) {
            this.fileName = fileName;
        }

        public String fileName() {
            return fileName;
        }
    }
}
