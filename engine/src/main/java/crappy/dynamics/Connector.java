package crappy.dynamics;

import crappy.math.Vec2;
import java.util.function.DoubleUnaryOperator;

/**
 * An elastic connector: Hooke's law with damping between an anchor on
 * each body, the tension passed through a truncation rule.
 *
 * <p>With d the anchor distance, L the natural length and ḋ the rate d grows at (relative anchor
 * velocity along the connector), the tension is T = truncate(k·(d - L) + c·ḋ). A positive T pulls
 * the anchors together: A gets +T·u and B gets -T·u at their anchors, u the unit vector from A's
 * anchor to B's, so each body also gets the torque r × F its lever arm r predicts. At d = 0 the
 * direction is undefined and no force is applied. The tension is evaluated afresh at every force
 * evaluation of every sub-step (never held from the start of the update), and acts only on bodies that take
 * engine forces (dynamic ones).
 */
public final class Connector {
    private final int id;
    private final Body bodyA;
    private final Body bodyB;
    private final double anchorAx;
    private final double anchorAy;
    private final double anchorBx;
    private final double anchorBy;
    /** NaN until the connector joins the world when the definition asked for the current distance. */
    private double naturalLength;
    private final double springConstant;
    private final double damping;
    private final DoubleUnaryOperator truncation;
    private final boolean collisionsEnabled;
    private final ConnectorDef def;
    /** Length and tension at the last force evaluation, for drawing and snapshots. */
    double length;
    double tension;
    boolean inWorld;

    Connector(int id, ConnectorDef def) {
        this.id = id;
        this.def = def;
        this.bodyA = def.bodyA();
        this.bodyB = def.bodyB();
        this.anchorAx = def.localAnchorA().x();
        this.anchorAy = def.localAnchorA().y();
        this.anchorBx = def.localAnchorB().x();
        this.anchorBy = def.localAnchorB().y();
        this.springConstant = def.springConstant();
        this.damping = def.damping();
        this.truncation = def.truncation();
        this.collisionsEnabled = def.collisionsEnabled();
        this.naturalLength = Double.isFinite(def.naturalLength()) ? def.naturalLength() : Double.NaN;
        this.length = Double.NaN;
        this.tension = 0.0;
    }

    /**
     * Called when the connector joins the world: measures the anchor distance, which becomes the
     * natural length if the definition gave none. Measuring here, at an apply point on the
     * simulation thread, rather than when another thread created the connector, keeps the result
     * independent of thread timing. A connector put back by a restore keeps its measured length.
     */
    void joinWorld() {
        length = currentLength();
        if (Double.isNaN(naturalLength)) {
            naturalLength = length;
        }
    }

    /**
     * Adds this connector's force to both bodies' accumulators at their current (trial) state.
     * Reads positions, angles and velocities of both bodies; writes their force and torque
     * accumulators and this connector's {@code length} and {@code tension}.
     */
    void applyForces() {
        Body a = bodyA;
        Body b = bodyB;
        double rax = a.cos * (anchorAx - a.localCx) - a.sin * (anchorAy - a.localCy);
        double ray = a.sin * (anchorAx - a.localCx) + a.cos * (anchorAy - a.localCy);
        double rbx = b.cos * (anchorBx - b.localCx) - b.sin * (anchorBy - b.localCy);
        double rby = b.sin * (anchorBx - b.localCx) + b.cos * (anchorBy - b.localCy);
        double dx = (b.cx + rbx) - (a.cx + rax);
        double dy = (b.cy + rby) - (a.cy + ray);
        double d = Math.sqrt(dx * dx + dy * dy);
        length = d;
        if (!(d > 0.0)) {
            tension = 0.0;
            return;
        }
        double ux = dx / d;
        double uy = dy / d;
        // Anchor velocity = v + ω × r = (vx - ω·ry, vy + ω·rx).
        double relVx = (b.vx - b.w * rby) - (a.vx - a.w * ray);
        double relVy = (b.vy + b.w * rbx) - (a.vy + a.w * rax);
        double lengthRate = relVx * ux + relVy * uy;
        double t = truncation.applyAsDouble(springConstant * (d - naturalLength) + damping * lengthRate);
        tension = t;
        a.addEngineForce(t * ux, t * uy, rax, ray);
        b.addEngineForce(-t * ux, -t * uy, rbx, rby);
    }

    private double currentLength() {
        double dx = worldAnchorBX() - worldAnchorAX();
        double dy = worldAnchorBY() - worldAnchorAY();
        return Math.sqrt(dx * dx + dy * dy);
    }

    public int id() {
        return id;
    }

    public Body bodyA() {
        return bodyA;
    }

    public Body bodyB() {
        return bodyB;
    }

    /** The body at the other end from {@code body}. */
    public Body other(Body body) {
        return body == bodyA ? bodyB : bodyA;
    }

    public Vec2 localAnchorA() {
        return def.localAnchorA();
    }

    public Vec2 localAnchorB() {
        return def.localAnchorB();
    }

    /** A's anchor in world coordinates. */
    public Vec2 worldAnchorA() {
        return new Vec2(worldAnchorAX(), worldAnchorAY());
    }

    /** B's anchor in world coordinates. */
    public Vec2 worldAnchorB() {
        return new Vec2(worldAnchorBX(), worldAnchorBY());
    }

    /** World x of A's anchor, without allocating: A's centre of mass + R_A·(anchor - centroid). */
    public double worldAnchorAX() {
        return bodyA.cx + (bodyA.cos * (anchorAx - bodyA.localCx) - bodyA.sin * (anchorAy - bodyA.localCy));
    }

    public double worldAnchorAY() {
        return bodyA.cy + (bodyA.sin * (anchorAx - bodyA.localCx) + bodyA.cos * (anchorAy - bodyA.localCy));
    }

    public double worldAnchorBX() {
        return bodyB.cx + (bodyB.cos * (anchorBx - bodyB.localCx) - bodyB.sin * (anchorBy - bodyB.localCy));
    }

    public double worldAnchorBY() {
        return bodyB.cy + (bodyB.sin * (anchorBx - bodyB.localCx) + bodyB.cos * (anchorBy - bodyB.localCy));
    }

    /**
     * The rest length actually used: the definition's, or when that was not finite the anchor
     * distance at the moment the connector joined the world (NaN until then).
     */
    public double naturalLength() {
        return naturalLength;
    }

    public double springConstant() {
        return springConstant;
    }

    public double damping() {
        return damping;
    }

    public DoubleUnaryOperator truncation() {
        return truncation;
    }

    public boolean collisionsEnabled() {
        return collisionsEnabled;
    }

    /** Anchor distance at the last force evaluation (on joining the world before any; NaN before that). */
    public double length() {
        return length;
    }

    /** Tension at the last force evaluation: positive pulls the bodies together. */
    public double tension() {
        return tension;
    }

    public boolean isInWorld() {
        return inWorld;
    }

    ConnectorDef def() {
        return def;
    }

    @Override
    public String toString() {
        return "connector " + id + " (body " + bodyA.id() + " to body " + bodyB.id() + ")";
    }
}
