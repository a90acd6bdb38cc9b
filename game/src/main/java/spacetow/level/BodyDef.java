package spacetow.level;

import crappy.math.Vec2;

/**
 * One body of a plain scene: type, pose, velocity, shape, material and collision filter.
 *
 * @param name            unique name within the scene, or null; connectors refer to bodies by name
 * @param tags            the body's layer bits
 * @param canCollideWith  layer bits it may touch; negative means anything
 * @param intangible      detects contacts and reports them but exerts no force
 * @param frozenPosition  position held fixed until unfrozen
 * @param frozenRotation  orientation held fixed until unfrozen
 * @param mass            mass replacing the shape's, or NaN
 * @param inertia         moment of inertia about the centre of mass replacing the shape's, or NaN
 * @param script          a kinematic body's scripted motion, or null
 */
public record BodyDef(String name, BodyKind type, Vec2 position, double angle, Vec2 velocity,
        double angularVelocity, ShapeDef shape, double density, double friction, double restitution,
        int tags, int canCollideWith, boolean intangible, boolean frozenPosition, boolean frozenRotation,
        double mass, double inertia, ScriptDef script) {
}
