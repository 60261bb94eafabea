<?xml version="1.0" encoding="UTF-8"?>
<root main_tree_to_execute="MainTree">
    <!-- ////////// -->
    <BehaviorTree ID="Attraction">
        <ReactiveSequence name="ReactiveSequence">
            <ReactiveFallback name="ReactiveFallback">
                <ReactiveSequence name="ReactiveSequence">
                    <Condition ID="Ifprob" arg0="{sn}" arg1="15.000" arg2="0.500" name="Ifprob"/>
                    <Action ID="Mulav" arg0="{vscr}" arg1="{vzero}" arg2="{arg0}" arg3="{vattr}" name="Mulav"/>
                </ReactiveSequence>
                <Action ID="Movcv" arg0="{vscr}" arg1="0" name="Movcv"/>
            </ReactiveFallback>
            <Action ID="Mulav" arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}" name="Mulav"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="FixedProbability">
        <Condition ID="Ifprob" arg0="{szero}" arg1="-0.250" arg2="{arg0}" name="Ifprob"/>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="MainTree">
        <ReactiveSequence name="ReactiveSequence">
            <SubTree ID="Porter" arg0="0.5" name="Porter"/>
            <Decorator ID="Repeati" arg0="2" name="Repeati">
                <SubTree ID="Attraction" arg0="-1" name="towards"/>
            </Decorator>
            <SubTree ID="Attraction" arg0="2.500" name="Attraction"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="Porter">
        <ReactiveSequence name="ReactiveSequence">
            <Inverter name="Inverter">
                <Condition ID="Ifsect" arg0="{vlift}" arg1="0" arg2="0" name="Ifsect"/>
            </Inverter>
            <Condition ID="Ifprob" arg0="{sp}" arg1="15.000" arg2="0.500" name="Ifprob"/>
            <SubTree ID="FixedProbability" arg0="{arg0}" name="FixedProbability"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <SubTree ID="Attraction">
            <input_port name="arg0" type="double">arg0: attraction (a &gt; 0) or repulsion (a &lt; 0) strength (f5)</input_port>
        </SubTree>
        <SubTree ID="FixedProbability">
            <input_port name="arg0" type="double">arg0: b, giving the probability 1/(1+exp(-b/4)) (fx53)</input_port>
        </SubTree>
        <Condition ID="Ifprob">
            <input_port name="arg0" type="double">arg0: s1, scalar entry read (S)</input_port>
            <input_port name="arg1" type="double">arg1: k, steepness (fx53)</input_port>
            <input_port name="arg2" type="double">arg2: l, centre (fx53)</input_port>
        </Condition>
        <Condition ID="Ifsect">
            <input_port name="arg0" type="Vector">arg0: s1, vector entry read (V)</input_port>
            <input_port name="arg1" type="int">arg1: i, sector centre pi*i/128 (angle8)</input_port>
            <input_port name="arg2" type="int">arg2: j, sector half-width pi*|j|/256 (i8)</input_port>
        </Condition>
        <Action ID="Movcv">
            <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
            <input_port name="arg1" type="int">arg1: i, direction pi*i/128 (angle8)</input_port>
        </Action>
        <Action ID="Mulav">
            <output_port name="arg0" type="Vector">arg0: d, vector entry written (V!)</output_port>
            <input_port name="arg1" type="Vector">arg1: s1, vector entry read (V)</input_port>
            <input_port name="arg2" type="double">arg2: f, real factor (f32)</input_port>
            <input_port name="arg3" type="Vector">arg3: s2, vector entry read (V)</input_port>
        </Action>
        <SubTree ID="Porter">
            <input_port name="arg0" type="double">arg0: b of FixedProbability (fx53)</input_port>
        </SubTree>
        <Decorator ID="Repeati">
            <input_port name="arg0" type="int">arg0: n, number of child successes (n100)</input_port>
        </Decorator>
    </TreeNodesModel>
    <!-- ////////// -->
</root>
