package spacetow.trace.diff;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.TreeMap;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;
import spacetow.trace.ContactField;
import spacetow.trace.ContactRecord;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;
import spacetow.trace.diff.Difference.Kind;

/**
 * The diff of two traces recorded with contacts (the sleeping stack) names the first contact that
 * differs: its update, its two bodies and the quantity, by bits; a trace without contacts diffs as
 * before, and recording contacts alone is no difference.
 */
class ContactDiffTest {
    private static final long UPDATES = 100;
    private static final long CHANGED = 10;

    @TempDir
    static Path dir;

    private static Trace with;
    private static Trace without;

    @BeforeAll
    static void record() throws IOException {
        Path scene = GoldenFixtures.repo().root().resolve("fixtures/scenes/sleeping-stack.json");
        RunInfo run = Runs.scene("sleeping-stack.json", Files.readString(scene, StandardCharsets.UTF_8), Map.of());
        Recorder.record(run, List.of(), UPDATES, RecordingOptions.defaults().withContacts(true), dir.resolve("with.mcap"));
        Recorder.record(run, List.of(), UPDATES, RecordingOptions.defaults(), dir.resolve("without.mcap"));
        with = TraceReader.read(dir.resolve("with.mcap"));
        without = TraceReader.read(dir.resolve("without.mcap"));
    }

    /** {@code with}, its update-{@code CHANGED} points replaced by {@code points}. */
    private static Trace changed(List<ContactRecord> points) {
        NavigableMap<Long, List<ContactRecord>> contacts = new TreeMap<>(with.contacts());
        contacts.put(CHANGED, points);
        return new Trace(with.run(), with.runMetadata(), with.environment(), with.inputs(), with.states(), with.events(),
                with.keyframes(), with.updates(), with.stateEvery(), with.keyframeEvery(), contacts);
    }

    /** The update's points with the last one's normal impulse one ulp larger. */
    private static List<ContactRecord> oneUlpMore() {
        List<ContactRecord> points = new ArrayList<>(with.contacts().get(CHANGED));
        ContactRecord last = points.get(points.size() - 1);
        double[] values = new double[ContactField.values().length];
        for (ContactField f : ContactField.values()) {
            values[f.ordinal()] = last.value(f);
        }
        values[ContactField.NORMAL_IMPULSE.ordinal()] = Math.nextUp(values[ContactField.NORMAL_IMPULSE.ordinal()]);
        points.set(points.size() - 1, new ContactRecord(last.bodyA(), last.roleA(), last.bodyB(), last.roleB(), values));
        return points;
    }

    @Test
    void aOneUlpImpulseChangeIsNamedByUpdateBodiesAndQuantity() {
        List<ContactRecord> points = oneUlpMore();
        DiffReport r = TraceDiff.compare(with, changed(points), Tolerance.exact(), "a", "b");
        assertFalse(r.same());
        Difference d = r.story().firstContact();
        int last = points.size() - 1;
        assertEquals(Kind.CONTACT, d.kind());
        assertEquals(CHANGED, d.update());
        assertEquals(points.get(last).bodies(), d.body());
        assertEquals("contact #" + last + " normalImpulse", d.field());
        assertEquals(1, r.count(Kind.CONTACT));
        assertEquals(d, r.first(), "the states are the same, so the contact is the first divergence");
        assertTrue(DiffText.render(r).contains("first divergence: contact at update " + CHANGED), DiffText.render(r));
    }

    @Test
    void aMissingPointIsACountDifference() {
        List<ContactRecord> points = new ArrayList<>(with.contacts().get(CHANGED));
        points.remove(points.size() - 1);
        Difference d = TraceDiff.compare(with, changed(points), Tolerance.exact(), "a", "b").story().firstContact();
        assertEquals("contact count", d.field());
        assertEquals((points.size() + 1) + " points", d.expected());
        assertEquals(points.size() + " points", d.actual());
    }

    @Test
    void underAToleranceContactsAreNotCompared() {
        DiffReport r = TraceDiff.compare(with, changed(oneUlpMore()), Tolerance.parse(List.of("position=1e-9")), "a", "b");
        assertNull(r.story().firstContact());
        assertTrue(r.same());
    }

    @Test
    void recordingContactsIsNotADifference() {
        DiffReport r = TraceDiff.compare(without, with, Tolerance.exact(), "a", "b");
        assertTrue(r.same(), DiffText.render(r));
        assertNull(r.story().firstContact());
        assertTrue(r.notes().stream().anyMatch(n -> n.startsWith("contacts differs")), r.notes().toString());
    }
}
