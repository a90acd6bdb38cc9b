package spacetow.trace.diff;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import spacetow.trace.JsonPaths;
import spacetow.trace.TraceFormat;
import spacetow.trace.diff.Difference.Kind;

/**
 * The run metadata of two traces compared, key by key in sorted order (deterministic): every key
 * of the run record except those only noted; never the environment record.
 *
 * @param differences one per differing key, or per differing member of a JSON object value
 * @param notes the differences that do not count, for a person
 */
record MetadataComparison(List<Difference> differences, List<String> notes) {
    /**
     * Run metadata that is reported but does not make traces differ: the engine version changes
     * with every release, a run reads the same from either trace format, recording contacts
     * adds a channel without changing the run, and the state-hash definition changes what the
     * hashes are, not the run (traces of two definitions compare by their states' bits alone); a
     * branch's parent file name and SHA-256 say which file it was made from, while its start is
     * parent_update and parent_state_hash, which are compared.
     */
    static final Set<String> NOTED_ONLY = Set.of("engine_version", "format_version", "contacts",
            TraceFormat.HASH_VERSION, TraceFormat.PARENT_FILE, TraceFormat.PARENT_SHA256);

    static MetadataComparison of(Map<String, String> expected, Map<String, String> actual, DiffOptions options) {
        List<Difference> differences = new ArrayList<>();
        List<String> notes = new ArrayList<>();
        TreeMap<String, String> keys = new TreeMap<>(expected);
        for (Map.Entry<String, String> entry : actual.entrySet()) {
            keys.putIfAbsent(entry.getKey(), entry.getValue());
        }
        for (String key : keys.keySet()) {
            String e = expected.getOrDefault(key, "(absent)");
            String a = actual.getOrDefault(key, "(absent)");
            if (e.equals(a) || options.ignored(key)) {
                continue;
            }
            if (NOTED_ONLY.contains(key)) {
                notes.add(key + " differs: expected " + e + ", got " + a + " (not compared)");
                continue;
            }
            for (Difference d : differences(key, e, a)) {
                if (!options.ignored(d.field())) {
                    differences.add(d);
                }
            }
        }
        return new MetadataComparison(List.copyOf(differences), List.copyOf(notes));
    }

    /**
     * One difference per differing member when both values are JSON objects (world_config:
     * "world_config.iterations: 100 / 25" says more than two long lines), else one for the key.
     */
    private static List<Difference> differences(String key, String e, String a) {
        List<Difference> result = new ArrayList<>();
        JsonNode en = JsonPaths.object(e);
        JsonNode an = JsonPaths.object(a);
        if (en != null && an != null) {
            TreeSet<String> names = new TreeSet<>();
            en.fieldNames().forEachRemaining(names::add);
            an.fieldNames().forEachRemaining(names::add);
            for (String name : names) {
                JsonNode ev = en.get(name);
                JsonNode av = an.get(name);
                if (ev == null || !ev.equals(av)) {
                    result.add(Difference.of(Kind.METADATA, 0, 0.0, "", key + "." + name,
                            ev == null ? "(absent)" : JsonPaths.text(ev), av == null ? "(absent)" : JsonPaths.text(av)));
                }
            }
        }
        if (result.isEmpty()) {
            result.add(Difference.of(Kind.METADATA, 0, 0.0, "", key, e, a));
        }
        return result;
    }
}
