package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.NavigableMap;
import java.util.Random;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;

class TimelineMarksTest {
    private static String event(String kind) {
        return "{\"update\":0,\"kind\":\"" + kind + "\"}";
    }

    @Test
    void theMostTellingKindMarksAnUpdateAndUnmarkedKindsAreIgnored() {
        TimelineMarks marks = new TimelineMarks();
        marks.accept(event("crash"), 7);
        marks.accept(event("respawn"), 7);
        marks.accept(event("tow_broken"), 9);
        marks.accept(event("tow_attached"), 9);
        marks.accept(event("thrust"), 11);
        marks.accept("{\"update\":12}", 12);
        assertEquals(new TreeMap<>(java.util.Map.of(7L, "crash", 9L, "tow_attached")), marks.marks());
    }

    @Test
    void pastTheCapOnlyTheLowestUpdatesStayMarkedWhateverTheOrder() {
        int cap = TimelineMarks.CAP;
        List<Long> updates = new ArrayList<>();
        for (long u = 1; u <= 3L * cap; u++) {
            updates.add(u);
        }
        Collections.shuffle(updates, new Random(22));
        TimelineMarks marks = new TimelineMarks();
        for (long u : updates) {
            marks.accept(event(u % 2 == 0 ? "crash" : "respawn"), u);
            marks.accept(event("tow_broken"), u);
        }
        NavigableMap<Long, String> kept = marks.marks();
        assertEquals(cap, kept.size());
        assertEquals(1L, kept.firstKey());
        assertEquals(cap, kept.lastKey());
        kept.forEach((u, kind) -> assertEquals(u % 2 == 0 ? "crash" : "respawn", kind, "update " + u));
        marks.accept(event("win"), cap + 1L);
        marks.accept(event("level_complete"), cap);
        assertEquals(cap, marks.marks().size(), "an event past the kept updates is not kept");
        assertEquals("level_complete", marks.marks().get((long) cap), "a kept update still takes a more telling kind");
    }

    @Test
    void theMarksOfATraceInMemoryAreCappedTheSameWay() {
        NavigableMap<Long, List<String>> events = new TreeMap<>();
        for (long u = 1; u <= TimelineMarks.CAP + 10; u++) {
            events.put(u, List.of(event("crash")));
        }
        NavigableMap<Long, String> marks = Timeline.marks(events);
        assertEquals(TimelineMarks.CAP, marks.size());
        assertEquals((long) TimelineMarks.CAP, marks.lastKey());
    }
}
