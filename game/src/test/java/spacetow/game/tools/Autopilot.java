package spacetow.game.tools;

import crappy.dynamics.BodyView;
import crappy.math.DMath;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.game.Rules;
import spacetow.input.InputFrame;

/**
 * Flies a game session along waypoints by choosing, each update, which keys to hold, and keeps
 * the frames it chose: a way to design input scripts that complete a level. It only reads the
 * session's public state and only acts through input frames, so replaying the recorded frames
 * reproduces the flight exactly. A position PD controller gives a wanted acceleration; the ship
 * turns its nose towards the thrust that acceleration needs (angle PD, bang-bang on the turn
 * keys) and pulses the thrust key so that its average force matches (sigma-delta modulation).
 */
public final class Autopilot {
    private static final Vec2 GRAVITY = new Vec2(0.0, -0.95);

    private final GameSession session;
    private final List<InputFrame> frames = new ArrayList<>();
    private final List<GameEvent> events = new ArrayList<>();
    private double duty;
    /** Position gain, velocity gain and acceleration limit; gentler while towing. */
    private double kp = 1.2;
    private double kd = 1.8;
    private double maxAccel = 1.0;

    public Autopilot(GameSession session) {
        this.session = session;
    }

    public List<InputFrame> frames() {
        return frames;
    }

    public List<GameEvent> events() {
        return events;
    }

    public void gains(double newKp, double newKd, double newMaxAccel) {
        kp = newKp;
        kd = newKd;
        maxAccel = newMaxAccel;
    }

    /** Flies to {@code target} until within {@code tolerance} and slower than {@code speed}; false if it took too long or crashed. */
    public boolean flyTo(Vec2 target, double tolerance, double speed, int maxUpdates) {
        for (int i = 0; i < maxUpdates; i++) {
            BodyView ship = session.ship();
            if (ship == null) {
                return false;
            }
            if (ship.centerOfMass().distance(target) < tolerance && ship.velocity().length() < speed) {
                return true;
            }
            step(control(ship, target, false));
        }
        return false;
    }

    /** Hovers at {@code target} for {@code n} updates, pressing tow throughout when {@code tow}. */
    public void hold(Vec2 target, int n, boolean tow) {
        for (int i = 0; i < n && session.ship() != null; i++) {
            step(control(session.ship(), target, tow));
        }
    }

    /** Holds no key for {@code n} updates. */
    public void idle(int n) {
        for (int i = 0; i < n; i++) {
            step(InputFrame.NONE);
        }
    }

    /** Holds {@code frame} for {@code n} updates. */
    public void press(InputFrame frame, int n) {
        for (int i = 0; i < n; i++) {
            step(frame);
        }
    }

    /** Flies towards {@code target} until an event of {@code kind} happens; false if it did not within the limit. */
    public boolean flyUntil(Vec2 target, Class<? extends GameEvent> kind, int maxUpdates) {
        for (int i = 0; i < maxUpdates; i++) {
            BodyView ship = session.ship();
            InputFrame frame = ship == null ? InputFrame.NONE : control(ship, target, false);
            if (step(frame).stream().anyMatch(kind::isInstance)) {
                return true;
            }
        }
        return false;
    }

    private List<GameEvent> step(InputFrame frame) {
        frames.add(frame);
        List<GameEvent> happened = session.step(frame);
        events.addAll(happened);
        return happened;
    }

    private InputFrame control(BodyView ship, Vec2 target, boolean tow) {
        Vec2 p = ship.centerOfMass();
        Vec2 v = ship.velocity();
        Vec2 want = target.minus(p).times(kp).minus(v.times(kd));
        double len = want.length();
        if (len > maxAccel) {
            want = want.times(maxAccel / len);
        }
        double mass = ship.mass() + (session.isTowing() && session.payload() != null ? session.payload().mass() : 0.0);
        Vec2 thrustAccel = want.minus(GRAVITY);
        double wantedAngle = DMath.atan2(-thrustAccel.x(), thrustAccel.y());
        // Never tip more than 60 degrees from upright: the thrust must keep holding the ship up.
        wantedAngle = Math.max(-1.05, Math.min(1.05, wantedAngle));
        double error = DMath.wrapAngle(wantedAngle - ship.angle());
        double wantedSpin = Math.max(-2.5, Math.min(2.5, 6.0 * error));
        double spinError = wantedSpin - ship.angularVelocity();
        boolean left = spinError > 0.15;
        boolean right = spinError < -0.15;
        Vec2 heading = new Vec2(-DMath.sin(ship.angle()), DMath.cos(ship.angle()));
        double along = thrustAccel.dot(heading);
        double capacity = Rules.THRUST_FORCE / mass;
        duty += Math.max(0.0, along) / capacity;
        boolean thrust = false;
        if (duty >= 1.0) {
            duty -= 1.0;
            thrust = true;
        }
        duty = Math.min(duty, 1.0);
        return new InputFrame(left, right, thrust, tow, false);
    }
}
