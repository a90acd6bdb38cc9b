package crappy.dynamics;

/**
 * Every changeable value of a body at one moment (its shape, mass and type never change), so the
 * body can be put back bit for bit. Angles are stored without their cosine and sine, which are
 * recomputed through the same deterministic function that produced them.
 *
 * @param asleep whether the body is asleep ({@link SleepSettings}); put back by {@link Dynamics#restore}
 *     after the connectors, whose insertion wakes their bodies
 * @param stillTime simulated seconds the body has been still (0 while sleeping is off)
 */
public record BodyState(Body body, double centerX, double centerY, double angle, double vx, double vy, double w,
        double pendingForceX, double pendingForceY, double pendingTorque, boolean positionFrozen,
        boolean rotationFrozen, boolean intangible, int tags, int canCollideWith, Object userData,
        BodyCallbacks callbacks, boolean asleep, double stillTime) {

    static BodyState of(Body b) {
        return new BodyState(b, b.cx, b.cy, b.angle, b.vx, b.vy, b.w, b.pendingForceX, b.pendingForceY,
                b.pendingTorque, b.isPositionFrozen(), b.isRotationFrozen(), b.isIntangible(), b.tags(),
                b.canCollideWith(), b.userData(), b.callbacks(), b.asleep, b.stillTime);
    }

    void applyTo(Body b) {
        b.restoreMotion(centerX, centerY, angle, vx, vy, w);
        b.pendingForceX = pendingForceX;
        b.pendingForceY = pendingForceY;
        b.pendingTorque = pendingTorque;
        b.clearUserForces();
        b.setPositionFrozen(positionFrozen);
        b.setRotationFrozen(rotationFrozen);
        b.setIntangible(intangible);
        b.setTags(tags);
        b.setCanCollideWith(canCollideWith);
        b.setUserData(userData);
        b.setCallbacks(callbacks);
    }
}
