package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import java.util.Map;
import spacetow.input.InputFrame;

/**
 * A trace seen one update at a time, in update order, as the replayer and the diff walk it: what
 * it was recorded from (known before any update), then for each update its input, recorded state,
 * events, keyframe and contacts. A {@link Trace} read whole is one; a {@link TraceStream} is one
 * that reads its file as the walk goes and lets go of what was walked, so that the memory it takes
 * does not grow with the trace.
 *
 * <p>The walk: {@link #has} says whether the trace lasts to an update (reading on as far as that
 * needs), the lookups give what the trace holds for an update it has, and {@link #release} says
 * that nothing at or before an update will be asked for again. {@link #updates()} is known once
 * {@link #has} has answered false or {@link #finish()} has read the rest.
 */
public interface TraceUpdates {
    RunInfo run();

    /** The run metadata record, keys sorted. */
    Map<String, String> runMetadata();

    /** The parent's update a branched trace continues from (its first keyframe), or 0 for a trace that starts at the beginning. */
    default long parentUpdate() {
        return run().parent() == null ? 0 : run().parent().update();
    }

    /**
     * The first update the trace holds: 1, or for a trace branched from another at update N
     * ({@code record --from-trace}), N + 1.
     */
    default long firstUpdate() {
        return parentUpdate() + 1;
    }

    /**
     * The state-hash definition its hashes were made with (metadata {@code hash_version}), or 0
     * when the trace does not say (recorded before the key was written, or not a number).
     */
    default int hashDefinition() {
        String value = runMetadata().get(TraceFormat.HASH_VERSION);
        return value != null && value.matches("[1-9][0-9]{0,8}") ? Integer.parseInt(value) : 0;
    }

    /** Whether the trace was recorded with contacts ({@code /contacts} on every update). */
    default boolean hasContacts() {
        return "true".equals(runMetadata().get("contacts"));
    }

    /**
     * Whether the run lasted to {@code update} ({@code update <= updates()}); once true, the
     * lookups below answer for every update from the last one released to {@code update}.
     */
    boolean has(long update);

    /** The input that drove {@code update}, or null when the trace holds none for it. */
    InputFrame input(long update);

    /** The state recorded after {@code update}, or null. */
    StateRecord state(long update);

    /** The events of {@code update}, as their JSON text, in order (empty when none). */
    List<String> events(long update);

    /** The keyframe of {@code update} as its JSON object, or null. */
    JsonNode keyframe(long update);

    /** The keyframe nearest at or before {@code update} among those not released, or null. */
    Map.Entry<Long, JsonNode> keyframeAtOrBefore(long update);

    /** The contact points recorded at {@code update}, or null when none were recorded. */
    List<ContactRecord> contacts(long update);

    /** Nothing at or before {@code update} will be asked for again. */
    void release(long update);

    /** Reads what is left without keeping it, so that {@link #updates()} is known; returns it. */
    long finish();

    /**
     * The number of updates the run lasted: its last recorded state (or input, when no state was
     * recorded). Known once {@link #has} answered false or {@link #finish()} returned.
     */
    long updates();

    /**
     * The last update any message of the trace names: {@link #updates()}, or more in a trace cut
     * short, whose records past its last state are held for the lookups (not for a replay). Known
     * when {@link #updates()} is.
     */
    long lastHeld();

    /**
     * Inputs recorded after the last update with a state: only a trace cut short (recovered after
     * a killed recorder) has any, and they are not replayed because their updates may be incomplete.
     */
    long inputsPastEnd();

    /** What {@link #updates()} will be as far as can be told before reading on (for a progress display). */
    long expectedUpdates();
}
