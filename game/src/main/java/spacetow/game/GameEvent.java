package spacetow.game;

import crappy.math.Vec2;

/**
 * Something that happened in a game session, stamped with the update it happened in: the 0-based
 * index of the input frame being applied (the first frame of a session is update 0). Events of
 * one update come out in the order the update's stages produced them. The recorder writes them to
 * the trace's {@code /events} channel; {@link #kind()} is their name there.
 */
public sealed interface GameEvent {
    int update();

    /** The event's name in traces, snake case ("tow_attached"). */
    String kind();

    /** The level began (also after the previous level was completed). */
    record LevelStarted(int update, String levelId) implements GameEvent {
        public String kind() {
            return "level_started";
        }
    }

    /** A frozen body started moving: the ship on the first directional input, the payload when hit or towed. */
    record Unfrozen(int update, Role what) implements GameEvent {
        public String kind() {
            return "unfrozen";
        }
    }

    /** The tow rope was attached between the ship's anchor and the payload's centre, {@code length} apart. */
    record TowAttached(int update, Vec2 shipAnchor, Vec2 payloadCenter, double length) implements GameEvent {
        public String kind() {
            return "tow_attached";
        }
    }

    /** The tow rope went away. */
    record TowBroken(int update, TowBreak reason) implements GameEvent {
        public String kind() {
            return "tow_broken";
        }
    }

    /** The ship or the payload was destroyed at {@code where} by touching a body on layer {@code hit}. */
    record Crash(int update, Role what, Vec2 where, Layer hit) implements GameEvent {
        public String kind() {
            return "crash";
        }
    }

    /** {@code count} debris pieces were spawned from the wreck of {@code from}, placed by a generator seeded with {@code seed}. */
    record DebrisSpawned(int update, Role from, int count, long seed) implements GameEvent {
        public String kind() {
            return "debris_spawned";
        }
    }

    /** After a crash, a key press put a fresh ship and payload at their start poses. */
    record Respawn(int update) implements GameEvent {
        public String kind() {
            return "respawn";
        }
    }

    /** An interlude's text is shown (the ship entered its region for the first time this level). */
    record InterludeShown(int update, String id) implements GameEvent {
        public String kind() {
            return "interlude_shown";
        }
    }

    /** The payload crossed the finish line at {@code payloadAt}. */
    record Win(int update, Vec2 payloadAt) implements GameEvent {
        public String kind() {
            return "win";
        }
    }

    /** The level is over (some time after the win); {@code fuelUsed} is its total thrust impulse. */
    record LevelComplete(int update, String levelId, double fuelUsed) implements GameEvent {
        public String kind() {
            return "level_complete";
        }
    }

    /** The last level was completed; the session ignores further input. */
    record GameComplete(int update) implements GameEvent {
        public String kind() {
            return "game_complete";
        }
    }

    /** Thrust was applied this update: {@code impulse} = thrust force × deltaT, {@code total} so far this level. */
    record FuelUsed(int update, double impulse, double total) implements GameEvent {
        public String kind() {
            return "fuel_used";
        }
    }
}
