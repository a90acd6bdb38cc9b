package spacetow.game;

import crappy.math.Vec2;
import java.io.IOException;

/**
 * Something that happened in a game session, stamped with the update it happened in: the 0-based
 * index of the input frame being applied (the first frame of a session is update 0). Events of
 * one update come out in the order the update's stages produced them. The recorder writes them to
 * the trace's {@code /events} channel; {@link #kind()} is their name there, and
 * {@link #writeFields} and {@link #read} are their fields there, in declaration order.
 */
public sealed interface GameEvent {
    int update();

    /** The event's name in traces, snake case ("tow_attached"). */
    String kind();

    /** Writes every field but {@link #update()}, in declaration order. */
    void writeFields(EventWriter out) throws IOException;

    /**
     * The event of kind {@code kind} stamped {@code update}, its fields taken from {@code in} as
     * {@link #writeFields} wrote them.
     *
     * @throws IllegalArgumentException when no event has that kind
     */
    static GameEvent read(String kind, int update, EventReader in) {
        return switch (kind) {
            case LevelStarted.KIND -> new LevelStarted(update, in.text("levelId"));
            case Unfrozen.KIND -> new Unfrozen(update, in.constant("what", Role.class));
            case TowAttached.KIND -> new TowAttached(update, in.point("shipAnchor"), in.point("payloadCenter"),
                    in.number("length"));
            case TowBroken.KIND -> new TowBroken(update, in.constant("reason", TowBreak.class));
            case Crash.KIND -> new Crash(update, in.constant("what", Role.class), in.point("where"),
                    in.constant("hit", Layer.class));
            case DebrisSpawned.KIND -> new DebrisSpawned(update, in.constant("from", Role.class),
                    (int) in.integer("count"), in.integer("seed"));
            case Respawn.KIND -> new Respawn(update);
            case InterludeShown.KIND -> new InterludeShown(update, in.text("id"));
            case Win.KIND -> new Win(update, in.point("payloadAt"));
            case LevelComplete.KIND -> new LevelComplete(update, in.text("levelId"), in.number("fuelUsed"));
            case GameComplete.KIND -> new GameComplete(update);
            case FuelUsed.KIND -> new FuelUsed(update, in.number("impulse"), in.number("total"));
            default -> throw new IllegalArgumentException("no game event has kind \"" + kind + "\"");
        };
    }

    /** The level began (also after the previous level was completed). */
    record LevelStarted(int update, String levelId) implements GameEvent {
        static final String KIND = "level_started";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.text("levelId", levelId);
        }
    }

    /** A frozen body started moving: the ship on the first directional input, the payload when hit or towed. */
    record Unfrozen(int update, Role what) implements GameEvent {
        static final String KIND = "unfrozen";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.constant("what", what);
        }
    }

    /** The tow rope was attached between the ship's anchor and the payload's centre, {@code length} apart. */
    record TowAttached(int update, Vec2 shipAnchor, Vec2 payloadCenter, double length) implements GameEvent {
        static final String KIND = "tow_attached";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.point("shipAnchor", shipAnchor);
            out.point("payloadCenter", payloadCenter);
            out.number("length", length);
        }
    }

    /** The tow rope went away. */
    record TowBroken(int update, TowBreak reason) implements GameEvent {
        static final String KIND = "tow_broken";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.constant("reason", reason);
        }
    }

    /** The ship or the payload was destroyed at {@code where} by touching a body on layer {@code hit}. */
    record Crash(int update, Role what, Vec2 where, Layer hit) implements GameEvent {
        static final String KIND = "crash";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.constant("what", what);
            out.point("where", where);
            out.constant("hit", hit);
        }
    }

    /** {@code count} debris pieces were spawned from the wreck of {@code from}, placed by a generator seeded with {@code seed}. */
    record DebrisSpawned(int update, Role from, int count, long seed) implements GameEvent {
        static final String KIND = "debris_spawned";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.constant("from", from);
            out.integer("count", count);
            out.integer("seed", seed);
        }
    }

    /** After a crash, a key press put a fresh ship and payload at their start poses. */
    record Respawn(int update) implements GameEvent {
        static final String KIND = "respawn";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) {
            // no fields of its own
        }
    }

    /** An interlude's text is shown (the ship entered its region for the first time this level). */
    record InterludeShown(int update, String id) implements GameEvent {
        static final String KIND = "interlude_shown";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.text("id", id);
        }
    }

    /** The payload crossed the finish line at {@code payloadAt}. */
    record Win(int update, Vec2 payloadAt) implements GameEvent {
        static final String KIND = "win";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.point("payloadAt", payloadAt);
        }
    }

    /** The level is over (some time after the win); {@code fuelUsed} is its total thrust impulse. */
    record LevelComplete(int update, String levelId, double fuelUsed) implements GameEvent {
        static final String KIND = "level_complete";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.text("levelId", levelId);
            out.number("fuelUsed", fuelUsed);
        }
    }

    /** The last level was completed; the session ignores further input. */
    record GameComplete(int update) implements GameEvent {
        static final String KIND = "game_complete";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) {
            // no fields of its own
        }
    }

    /** Thrust was applied this update: {@code impulse} = thrust force × deltaT, {@code total} so far this level. */
    record FuelUsed(int update, double impulse, double total) implements GameEvent {
        static final String KIND = "fuel_used";

        public String kind() {
            return KIND;
        }

        public void writeFields(EventWriter out) throws IOException {
            out.number("impulse", impulse);
            out.number("total", total);
        }
    }
}
