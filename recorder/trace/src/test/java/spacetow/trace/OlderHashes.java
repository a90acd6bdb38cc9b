package spacetow.trace;

import java.io.IOException;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.BiFunction;
import spacetow.mcap.Channel;
import spacetow.mcap.Message;
import spacetow.mcap.Metadata;

/** Test traces as an older state-hash definition would have left them: no {@code hash_version}, hashes edited. */
final class OlderHashes {
    private OlderHashes() {
    }

    /**
     * {@code in} copied to {@code out} without {@code hash_version} in its run metadata, the data
     * of each {@code /state} and {@code /keyframes} message replaced by {@code edit(topic, data)}.
     */
    static Path copy(Path in, Path out, BiFunction<String, byte[], byte[]> edit) throws IOException {
        Map<Integer, String> topics = new HashMap<>();
        McapRecordCopy.copy(in, out, r -> {
            if (r instanceof Metadata m && m.name().equals(TraceFormat.RUN_METADATA)) {
                Map<String, String> values = new TreeMap<>(m.metadata());
                values.remove(TraceFormat.HASH_VERSION);
                return new Metadata(m.name(), values);
            }
            if (r instanceof Channel c) {
                topics.put(c.id(), c.topic());
            }
            String topic = r instanceof Message m ? topics.get(m.channelId()) : null;
            if (r instanceof Message m && (TraceFormat.STATE.equals(topic) || TraceFormat.KEYFRAMES.equals(topic))) {
                return new Message(m.channelId(), m.sequence(), m.logTime(), m.publishTime(), edit.apply(topic, m.data()));
            }
            return r;
        });
        return out;
    }
}
