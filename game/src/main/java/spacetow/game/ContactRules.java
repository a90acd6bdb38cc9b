package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.BodyCallbacks;
import crappy.dynamics.BodyView;
import crappy.math.DMath;
import crappy.math.Vec2;
import java.util.function.BiConsumer;

/**
 * What a touch means in SpaceTow (docs/game-rules.md): the ship or payload hitting a wall crashes
 * it, the ship and payload touching wake a frozen payload (and crash the ship), the payload on the
 * finish line wins; and what follows: the rope breaking, debris spawning. The engine calls these
 * rules from the ship's and the payload's callbacks during {@code World.update()}, in body id
 * order, so they run in the same order on every run. Reads and writes the session's
 * {@link PlayState}.
 */
final class ContactRules {
    private final PlayState s;

    ContactRules(PlayState state) {
        this.s = state;
    }

    /** {@code body}, a new ship, with its contacts going to the ship rules. */
    Body asShip(Body body) {
        return touching(body, this::shipTouched);
    }

    /** {@code body}, a new payload, with its contacts going to the payload rules. */
    Body asPayload(Body body) {
        return touching(body, this::payloadTouched);
    }

    private static Body touching(Body body, BiConsumer<Body, BodyView> rule) {
        body.setCallbacks(new BodyCallbacks() {
            @Override
            public void collidedWith(BodyView other) {
                rule.accept(body, other);
            }
        });
        return body;
    }

    private void shipTouched(Body self, BodyView other) {
        if (self != s.ship || !(s.phase == Phase.PLAYING || s.phase == Phase.CRASHED)) {
            return;
        }
        Layer layer = Layer.ofTags(other.tags());
        if (layer == Layer.PAYLOAD && s.payloadFrozen) {
            unfreezePayload();
        }
        if (layer == Layer.WALLS || layer == Layer.PAYLOAD) {
            crash(Role.SHIP, layer);
        }
    }

    private void payloadTouched(Body self, BodyView other) {
        if (self != s.payload) {
            return;
        }
        Layer layer = Layer.ofTags(other.tags());
        if (layer == Layer.SHIP && s.payloadFrozen) {
            unfreezePayload();
        } else if (layer == Layer.FINISH_LINE && s.phase == Phase.PLAYING) {
            win();
        } else if (layer == Layer.WALLS && (s.phase == Phase.PLAYING || s.phase == Phase.CRASHED)) {
            crash(Role.PAYLOAD, layer);
        }
    }

    /** A frozen payload starts moving (hit by the ship, or towed). */
    void unfreezePayload() {
        if (s.payloadFrozen) {
            s.payloadFrozen = false;
            s.payload.setPositionFrozen(false);
            s.payload.setRotationFrozen(false);
            s.emit(new GameEvent.Unfrozen(s.update, Role.PAYLOAD));
        }
    }

    private void crash(Role role, Layer hit) {
        Body body = role == Role.SHIP ? s.ship : s.payload;
        Vec2 where = body.centerOfMass();
        breakRope(role == Role.SHIP ? TowBreak.SHIP_CRASHED : TowBreak.PAYLOAD_CRASHED);
        s.emit(new GameEvent.Crash(s.update, role, where, hit));
        Vec2 velocity = body.velocity();
        s.world.removeBody(body);
        if (role == Role.SHIP) {
            s.ship = null;
        } else {
            s.payload = null;
        }
        spawnDebris(role, where, velocity);
        if (s.phase == Phase.PLAYING) {
            s.phase = Phase.CRASHED;
            s.crashSite = where;
        }
    }

    private void win() {
        s.phase = Phase.WON;
        s.winUpdate = s.update;
        s.emit(new GameEvent.Win(s.update, s.payload.centerOfMass()));
        breakRope(TowBreak.LEVEL_WON);
    }

    private void breakRope(TowBreak reason) {
        if (s.rope != null) {
            s.world.removeConnector(s.rope);
            s.rope = null;
            s.emit(new GameEvent.TowBroken(s.update, reason));
        }
    }

    /** Cosmetic wreckage: positions, velocities and spins drawn from a generator seeded by session seed, update and role. */
    private void spawnDebris(Role from, Vec2 where, Vec2 velocity) {
        long debrisSeed = SplitMix64.mix(s.seed ^ SplitMix64.mix(((long) s.update << 1) | from.ordinal()));
        SplitMix64 random = new SplitMix64(debrisSeed);
        for (int i = 0; i < Rules.DEBRIS_PIECES; i++) {
            double direction = random.between(0.0, DMath.TWO_PI);
            double spread = random.between(0.0, Rules.DEBRIS_SCATTER);
            double speed = random.between(0.2, 1.0) * Rules.DEBRIS_SPEED;
            Vec2 unit = Vec2.fromAngle(direction);
            Body piece = s.world.addBody(LevelBodies.debris(where.plus(unit.times(spread)), random.between(0.0, DMath.TWO_PI),
                    velocity.times(0.5).plus(unit.times(speed)), random.between(-1.0, 1.0) * Rules.DEBRIS_SPIN));
            s.debrisBorn.put(piece.id(), s.update);
        }
        s.emit(new GameEvent.DebrisSpawned(s.update, from, Rules.DEBRIS_PIECES, debrisSeed));
    }
}
