package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import com.google.protobuf.CodedOutputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Arrays;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * {@link ProtoBuffer}'s strings are what the generated code's {@link CodedOutputStream} writes
 * (ASCII copied in one pass, anything else through UTF-8, an unpaired surrogate as '?'), and a
 * nested message whose length is computed first ({@link ProtoBuffer#lengthPrefix}) has the bytes
 * of one whose length is filled in afterwards, for bodies whose length takes one and two bytes.
 */
class ProtoBufferTest {
    @ParameterizedTest
    @ValueSource(strings = {"ship", "update 12: fuel_used impulse=0.0125", "débris", "\u00e9\u4e2d\ud83d\ude80",
        "half \ud83d pair", ""})
    void stringIsWhatTheGeneratedCodeWrites(String value) throws IOException {
        ProtoBuffer buffer = new ProtoBuffer();
        buffer.uint64(1, 7);
        buffer.string(3, new StringBuilder(value));
        ByteArrayOutputStream expected = new ByteArrayOutputStream();
        CodedOutputStream out = CodedOutputStream.newInstance(expected);
        out.writeUInt64(1, 7);
        if (!value.isEmpty()) {
            out.writeString(3, value);
        }
        out.flush();
        assertArrayEquals(expected.toByteArray(), Arrays.copyOf(buffer.array(), buffer.size()), value);
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 14, 15, 16, 200})
    void lengthComputedFirstGivesTheBytesOfLengthFilledInAfter(int doubles) {
        ProtoBuffer after = new ProtoBuffer();
        int mark = after.beginMessage(2);
        ProtoBuffer first = new ProtoBuffer();
        int length = 0;
        for (int i = 0; i < doubles; i++) {
            length += ProtoBuffer.doubleSize(i * 0.5);
        }
        first.lengthPrefix(2, length);
        for (int i = 0; i < doubles; i++) {
            after.dbl(1, i * 0.5);
            first.dbl(1, i * 0.5);
        }
        after.endMessage(mark);
        assertEquals(ProtoBuffer.fieldSize(length), first.size());
        assertArrayEquals(Arrays.copyOf(after.array(), after.size()), Arrays.copyOf(first.array(), first.size()));
    }
}
